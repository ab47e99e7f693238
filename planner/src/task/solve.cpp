// The one solve pipeline: translate, ground, search, render, each phase reported to the
// observer and timed against one budget.

#include <chrono>
#include <new>
#include <optional>

#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {

namespace {

using Clock = std::chrono::steady_clock;
using Seconds = std::chrono::duration<double>;

// The state of one solve() call: the result so far, the clock and the observer.
class Pipeline {
 public:
  Pipeline(const SolveOptions& options, double parse_seconds)
      : options_(options), search_(options.search), start_(Clock::now()) {
    result.parse_seconds = parse_seconds;
  }

  void start(SolvePhase phase) const {
    if (options_.observer && options_.observer->on_phase_start) options_.observer->on_phase_start(phase);
  }
  void end(SolvePhase phase) {
    result.total_seconds = result.parse_seconds + Seconds(Clock::now() - start_).count();
    if (options_.observer && options_.observer->on_phase_end) {
      options_.observer->on_phase_end(phase, result);
    }
  }

  // What is left of the time limit (none: no limit); OutOfTime in the result when nothing is.
  bool out_of_time() {
    if (!options_.search.time_limit) return false;
    if (remaining() > Seconds::zero()) return false;
    result.status = SearchStatus::OutOfTime;
    return true;
  }
  Seconds remaining() const {
    return *options_.search.time_limit - Seconds(result.parse_seconds) - (Clock::now() - start_);
  }

  void ground(const PlanningProblem& problem) {
    start(SolvePhase::Translate);
    const auto translate_start = Clock::now();
    LiftedTask lifted;
    try {
      lifted = translate(problem.domain, problem.problem);
    } catch (const grammar::ParseError& error) {
      throw LoadError(error, problem.sources);
    }
    result.grounding_statistics.translate_seconds = Seconds(Clock::now() - translate_start).count();
    end(SolvePhase::Translate);
    start(SolvePhase::Ground);
    const double translate_seconds = result.grounding_statistics.translate_seconds;
    GroundingResult grounded = planner::ground(lifted);
    result.grounding_statistics = grounded.statistics;
    result.grounding_statistics.translate_seconds = translate_seconds;
    result.unsolvable_by_grounding = !grounded.goal_relaxed_reachable;
    if (grounded.task) set_task(std::make_shared<const GroundTask>(std::move(*grounded.task)));
    end(SolvePhase::Ground);
    if (result.task) refuse_unsupported(lifted, problem);
  }

  // The configuration for the task in place of an implied one, if any: hmax for an implied
  // LM-cut, which cannot handle conditional effects or derived predicates; lazy GBF with FF
  // for an implied lama-first on such a task, where it was measured faster
  // (benchmarks/RESULTS.md, session 13).
  std::optional<SearchOptions> replacement() const {
    const GroundTask& task = *result.task;
    if (!task.has_conditional_effects() && !task.has_axioms()) return std::nullopt;
    SearchOptions replaced = search_;
    if (options_.implied_heuristic && search_.heuristic == HeuristicKind::LmCut &&
        !unsupported_configuration(task, search_).empty()) {
      replaced.heuristic = HeuristicKind::HMax;
    } else if (options_.implied_search && search_.algorithm == SearchAlgorithm::LamaFirst) {
      replaced.algorithm = SearchAlgorithm::LazyGreedy;
      replaced.heuristic = HeuristicKind::FF;
      replaced.preferred_operators = true;
    } else {
      return std::nullopt;
    }
    if (!unsupported_configuration(task, replaced).empty()) return std::nullopt;
    return replaced;
  }

  // An implied configuration replaced for the task (replacement()), said in the note; or the
  // configuration cannot handle the task: an Unsupported error located at the first action
  // with conditional effects (or the first axiom).
  void refuse_unsupported(const LiftedTask& lifted, const PlanningProblem& problem) {
    if (const auto replaced = replacement(); replaced) {
      const GroundTask& task = *result.task;
      const char* what = !task.has_axioms() ? "conditional effects"
                         : task.has_conditional_effects()
                             ? "conditional effects and derived predicates"
                             : "derived predicates";
      result.configuration_note =
          replaced->algorithm == search_.algorithm
              ? std::string("hmax instead of lmcut, which does not support ") + what
              : std::string("lazy-gbf with ff instead of lama-first, the default with ") + what;
      search_ = *replaced;
      return;
    }
    const std::string reason = unsupported_configuration(*result.task, search_);
    if (reason.empty()) return;
    grammar::SourceLocation location;
    for (const auto& schema : lifted.schemas) {
      if (!schema.conditional_effects.empty()) {
        location = schema.location;
        break;
      }
    }
    if (!location.known() && !lifted.axioms.empty()) location = lifted.axioms.front().location;
    throw LoadError(grammar::ParseError(grammar::DiagnosticKind::Unsupported, location,
                                        "not supported: " + reason),
                    problem.sources);
  }

  void set_task(std::shared_ptr<const GroundTask> task) {
    result.task = std::move(task);
    result.facts = result.task->num_facts();
    result.operators = result.task->operators.size();
    result.mutex_groups = result.task->mutex_groups.size();
    result.plan.unit_cost = !result.task->has_action_costs;
  }

  void search_and_render() {
    SearchOptions search_options = search_;
    if (search_options.time_limit) search_options.time_limit = remaining();
    start(SolvePhase::Search);
    std::vector<FoundPlan> improving;  // an anytime search's plans
    try {
      SearchResult found = planner::search(*result.task, search_options);
      result.status = found.status;
      result.search_statistics = found.statistics;
      result.plan.cost = found.cost;
      result.plan_operators = std::move(found.plan);
      improving = std::move(found.plans);
    } catch (const std::bad_alloc&) {
      result.status = SearchStatus::OutOfMemory;
    }
    end(SolvePhase::Search);
    if (result.status != SearchStatus::Solved) return;
    start(SolvePhase::Render);
    // Operators that only reach a disjunctive goal are not steps of the plan.
    std::erase_if(result.plan_operators,
                  [&](OperatorId id) { return result.task->operators[id].reaches_goal; });
    result.plan.steps = plan_steps(*result.task, result.plan_operators);
    for (const FoundPlan& found_plan : improving) {
      Plan& plan = result.plans.emplace_back();
      plan.steps = plan_steps(*result.task, found_plan.plan);
      plan.cost = found_plan.cost;
      plan.unit_cost = result.plan.unit_cost;
    }
    end(SolvePhase::Render);
  }

  SolveResult result;

 private:
  const SolveOptions& options_;
  SearchOptions search_;  // options_.search, or what replaced it for this task
  Clock::time_point start_;
};

}  // namespace

std::string to_string(SolvePhase phase) {
  switch (phase) {
    case SolvePhase::Parse: return "parse";
    case SolvePhase::Translate: return "translate";
    case SolvePhase::Ground: return "ground";
    case SolvePhase::Search: return "search";
    case SolvePhase::Render: return "render";
  }
  return "parse";
}

SolveResult solve(const PlanningProblem& problem, const SolveOptions& options) {
  Pipeline pipeline(options, problem.parse_seconds);
  pipeline.end(SolvePhase::Parse);
  if (pipeline.out_of_time()) return std::move(pipeline.result);
  pipeline.ground(problem);
  if (pipeline.result.unsolvable_by_grounding) {
    pipeline.result.status = SearchStatus::Unsolvable;
    return std::move(pipeline.result);
  }
  if (pipeline.out_of_time()) return std::move(pipeline.result);
  pipeline.search_and_render();
  return std::move(pipeline.result);
}

SolveResult solve(std::shared_ptr<const GroundTask> task, const SolveOptions& options) {
  Pipeline pipeline(options, 0.0);
  pipeline.set_task(std::move(task));
  pipeline.result.grounding_statistics.fluent_facts = pipeline.result.facts;
  pipeline.result.grounding_statistics.operators = pipeline.result.operators;
  pipeline.search_and_render();
  return std::move(pipeline.result);
}

SolveResult solve(const GroundTask& task, const SolveOptions& options) {
  // Not copied: the result's task points at the caller's.
  return solve(std::shared_ptr<const GroundTask>(&task, [](const GroundTask*) {}), options);
}

}  // namespace lookahead::planner
