#pragma once
// The embedding API: from PDDL (files, strings, or a problem built in code over a parsed
// domain) to a plan with statistics, in-process.
//
//   auto problem = lookahead::planner::load_files("domain.pddl", "p01.pddl");
//   lookahead::planner::SolveOptions options;            // lazy GBF + FF + preferred ops
//   auto result = lookahead::planner::solve(problem, options);
//   if (result.status == SearchStatus::Solved) std::cout << to_ipc_plan(result.plan);
//
// Errors in the input are thrown as grammar::ParseError carrying located diagnostics with a
// kind (syntax, semantic, unsupported, unreadable, limit; see grammar/diagnostics.hpp). The
// loaders throw LoadError, a ParseError that also keeps the texts read, so that a program can
// render the source line and caret of each error.
//
// Exceptions: load_files, load_strings, load_domain_file, make_problem and parse_ipc_plan
//  throw grammar::ParseError (LoadError from the loaders), each diagnostic with its kind (an
//  unreadable file is kind `unreadable`). solve(const PlanningProblem&) throws
//  grammar::ParseError for constructs outside the supported fragment; both solve() overloads
//  report exhausted memory as SearchStatus::OutOfMemory and throw std::length_error or
//  std::overflow_error for tasks beyond the search's id and cost ranges (search.hpp).
//  validate() throws grammar::ParseError when the problem cannot be translated; an invalid
//  plan is a result, not an exception. to_ipc_plan() throws nothing but std::bad_alloc.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lookahead/grammar/ast.hpp"
#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/grammar/parser.hpp"
#include "lookahead/planner/ground_task.hpp"
#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/plan_step.hpp"
#include "lookahead/planner/search.hpp"

namespace lookahead::planner {

// The texts a task was read from, by file label, for the source line and caret under each
// rendered diagnostic. Empty for a problem built in code.
class SourceTexts {
 public:
  void add(const std::string& file, std::string text);
  // grammar::render with the text of the file the diagnostic points into (when known).
  std::string render(const grammar::Diagnostic& diagnostic) const;
  std::string render(const std::vector<grammar::Diagnostic>& diagnostics) const;

 private:
  std::map<std::string, std::string> texts_;
};

// Thrown by the loaders: the ParseError of the file that failed, and the texts read so far.
class LoadError : public grammar::ParseError {
 public:
  LoadError(const grammar::ParseError& error, SourceTexts sources)
      : grammar::ParseError(error), sources_(std::move(sources)) {}
  const SourceTexts& sources() const { return sources_; }

 private:
  SourceTexts sources_;
};

// A parsed and checked domain and problem, with the source texts kept for error rendering.
struct PlanningProblem {
  grammar::ast::Domain domain;
  grammar::ast::Problem problem;
  std::vector<grammar::Diagnostic> warnings;
  SourceTexts sources;
  double parse_seconds = 0.0;
};

// Files are read through the guarded reader (regular files only, size cap). Throw LoadError.
PlanningProblem load_files(const std::string& domain_path, const std::string& problem_path,
                           const grammar::ParseOptions& options = {});
// `domain_label` and `problem_label` name the texts in diagnostics.
PlanningProblem load_strings(const std::string& domain_text, const std::string& problem_text,
                             const grammar::ParseOptions& options = {},
                             const std::string& domain_label = "<domain>",
                             const std::string& problem_label = "<problem>");
// A domain alone (`planner check DOMAIN`): the problem is empty (no objects, no goal) and
// names the domain, so that translate() checks the domain's actions.
PlanningProblem load_domain_file(const std::string& domain_path,
                                 const grammar::ParseOptions& options = {});

// A problem built in code over a parsed domain: objects with their types, true init atoms,
// and a conjunctive goal of atoms (`negated` for a goal that the atom be false).
struct ObjectSpec {
  std::string name;
  std::string type;  // "object" when untyped
};
struct AtomSpec {
  std::string predicate;
  std::vector<std::string> arguments;
  bool negated = false;  // goals only
};
// Names are lower-cased. When the domain declares (total-cost), the problem gets
// (= (total-cost) 0) and (:metric minimize (total-cost)) as its own files would. Throws
// grammar::ParseError when grammar::check_problem finds errors (undefined names, arity,
// types); its warnings are kept in PlanningProblem::warnings.
PlanningProblem make_problem(const grammar::ast::Domain& domain, const std::string& name,
                             const std::vector<ObjectSpec>& objects,
                             const std::vector<AtomSpec>& init, const std::vector<AtomSpec>& goal);

// Translation to the lifted task and grounding by relaxed reachability (GroundingStatistics
// and GroundingResult: lifted_task.hpp). Throws LoadError (with the problem's source texts)
// for constructs outside the supported fragment. See lifted_task.hpp for the two steps
// separately (translate, then ground a LiftedTask).
GroundingResult ground(const PlanningProblem& problem);

struct Plan {
  std::vector<PlanStep> steps;
  Cost cost = 0;
  bool unit_cost = true;
};

// The plan in IPC format: one "(action arg ...)" per line, then "; cost = N (unit cost)" or
// "; cost = N (general cost)".
std::string to_ipc_plan(const Plan& plan);
// Reads an IPC plan (comments and blank lines skipped); throws ParseError on bad syntax.
std::vector<PlanStep> parse_ipc_plan(const std::string& text, const std::string& file);
// The same from a file, through the guarded reader; throws LoadError (with the plan's text).
std::vector<PlanStep> load_plan_file(const std::string& path);

// The phases of solve(), in order. Parse happened before solve() (the loaders), and is
// reported first with the loaders' time; Render turns the plan's operator ids into steps.
enum class SolvePhase { Parse, Translate, Ground, Search, Render };
std::string to_string(SolvePhase phase);  // "parse", "translate", ...

struct SolveResult;

// Phase events for a user interface or a watchdog; all optional, called on the caller's
// thread. on_phase_end gets the result as filled in so far (that phase's statistics included).
struct SolveObserver {
  std::function<void(SolvePhase phase)> on_phase_start;
  std::function<void(SolvePhase phase, const SolveResult& so_far)> on_phase_end;
};

// search.time_limit covers the whole run, parse time included: each phase gets what is left
// (OutOfTime without searching when nothing is). search.observer reports search progress.
struct SolveOptions {
  SearchOptions search;
  const SolveObserver* observer = nullptr;
  // The heuristic is a default, not asked for: when it cannot handle the task (LM-cut and
  // conditional effects) hmax, also admissible, replaces it (SolveResult::configuration_note).
  bool implied_heuristic = false;
  // The search is a default, not asked for: on a task with conditional effects or derived
  // predicates lazy greedy best-first search with FF and preferred operators replaces
  // lama-first, being faster there (SolveResult::configuration_note).
  bool implied_search = false;
};

struct SolveResult {
  SearchStatus status = SearchStatus::Unsolvable;
  bool unsolvable_by_grounding = false;  // the goal is unreachable in the relaxation: no search
  Plan plan;
  std::vector<OperatorId> plan_operators;  // the plan as ids into task->operators
  std::vector<Plan> plans;  // an anytime search: every plan found, strictly improving
  std::shared_ptr<const GroundTask> task;  // null: not grounded, or the goal unreachable
  SearchStatistics search_statistics;
  GroundingStatistics grounding_statistics;
  std::size_t facts = 0;
  std::size_t operators = 0;
  std::size_t mutex_groups = 0;
  double parse_seconds = 0.0;
  double total_seconds = 0.0;  // parse included
  std::string configuration_note;  // how and why the search configuration was changed, or empty
};

// The one pipeline: translate, ground, search, render. Throws LoadError (with the problem's
// source texts) when the translation refuses the task; std::bad_alloc escapes only from
// translation and grounding (the search's becomes OutOfMemory).
SolveResult solve(const PlanningProblem& problem, const SolveOptions& options = {});
// Solve an already grounded task (the search and render phases only).
SolveResult solve(std::shared_ptr<const GroundTask> task, const SolveOptions& options = {});
// The same without a copy: the result's task points at `task` (valid while `task` lives).
SolveResult solve(const GroundTask& task, const SolveOptions& options = {});

// Plan validation on the lifted task (independent of grounding): applies the steps in order.
struct ValidationResult {
  bool valid = false;
  std::optional<std::size_t> failed_step;  // 0-based index of the first inapplicable step
  std::string message;                      // e.g. "step 3 (move a b): precondition (at a) is false"
                                            // (steps counted from 1 in messages, as in the file)
  std::vector<std::string> unmet_goals;     // when all steps applied but the goal does not hold
  Cost cost = 0;
};
ValidationResult validate(const PlanningProblem& problem, const std::vector<PlanStep>& plan);

}  // namespace lookahead::planner
