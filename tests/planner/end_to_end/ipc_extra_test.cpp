// IPC domains that are not among benchmarks/ipc (pddl/ipc-extra): one problem of each is
// solved by the default configuration (lazy GBF + FF + preferred operators) and the plan
// validated on the lifted task. Then the edges of the supported fragment: numeric conditions
// are rejected as "not supported" at their location, ADL variants of
// an action are solved, STRIPS details (equality, constants,
// zero-parameter actions, costs from static functions) are handled.

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lookahead/planner/planner.hpp"

namespace lookahead::planner {
namespace {

namespace fs = std::filesystem;
const fs::path kExtra = fs::path(LOOKAHEAD_SOURCE_DIR) / "pddl" / "ipc-extra";

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct ExtraCase {
  std::string folder;
  std::string domain;  // file in the folder
  std::string problem;
  // No plan is shorter: breadth-first search's length where it finishes in seconds (barman,
  // nomystery, openstacks, parking, pegsol, scanalyzer, storage), else a bound by hand.
  std::size_t min_steps;
};

void PrintTo(const ExtraCase& c, std::ostream* os) {
  *os << c.folder << "/" << c.problem;
}

std::vector<ExtraCase> extra_cases() {
  return {
      {"barman", "domain.pddl", "p03.pddl", 24},
      {"childsnack", "domain.pddl", "p03.pddl", 30},
      {"floortile", "domain.pddl", "p03.pddl", 20},
      {"grid", "domain.pddl", "p03.pddl", 20},
      {"nomystery", "domain.pddl", "p03.pddl", 21},
      {"openstacks", "domain.pddl", "p01.pddl", 19},
      {"parking", "domain.pddl", "p03.pddl", 12},
      {"pegsol", "domain.pddl", "p03.pddl", 19},
      {"pegsol", "domain-negative.pddl", "p03.pddl", 19},
      {"rovers", "domain.pddl", "p03.pddl", 20},
      {"scanalyzer", "domain.pddl", "p01.pddl", 4},
      {"storage", "domain.pddl", "p03.pddl", 17},
      {"tpp", "domain.pddl", "p03.pddl", 20},
      {"transport", "domain.pddl", "p03.pddl", 20},
      {"zenotravel", "domain.pddl", "p03.pddl", 15},
  };
}

class IpcExtra : public ::testing::TestWithParam<ExtraCase> {};

TEST_P(IpcExtra, DefaultConfigurationSolvesAndThePlanValidates) {
  const ExtraCase& c = GetParam();
  const PlanningProblem problem =
      load_files((kExtra / c.folder / c.domain).string(), (kExtra / c.folder / c.problem).string());
  EXPECT_TRUE(problem.warnings.empty()) << problem.warnings.front().message;
  // The defaults of `planner solve` (lama-first with type-based exploration, lazy GBF where
  // it cannot run), Fast Downward's lama-first, and the library's default lazy GBF + FF.
  SolveOptions cli;
  cli.search.algorithm = SearchAlgorithm::LamaFirst;
  cli.implied_search = true;
  SolveOptions fd_lama;
  fd_lama.search = *named_configuration("lama-first");
  SolveOptions library;
  for (SolveOptions* options : {&cli, &fd_lama, &library}) {
    options->search.time_limit = std::chrono::seconds(20);
    const SolveResult result = solve(problem, *options);
    SCOPED_TRACE(to_string(options->search.algorithm) + (options == &cli ? " (cli)" : ""));
    ASSERT_EQ(result.status, SearchStatus::Solved);
    EXPECT_GE(result.plan.steps.size(), c.min_steps);
    const ValidationResult validation = validate(problem, result.plan.steps);
    EXPECT_TRUE(validation.valid) << validation.message;
    EXPECT_EQ(validation.cost, result.plan.cost);
  }
}

std::string extra_case_name(const ::testing::TestParamInfo<ExtraCase>& info) {
  std::string name = info.param.folder + "_" + info.param.domain + "_" + info.param.problem;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Domains, IpcExtra, ::testing::ValuesIn(extra_cases()), extra_case_name);

TEST(IpcExtraFolder, EveryDomainFolderIsTestedAndListedInTheReadme) {
  std::set<std::string> tested;
  for (const ExtraCase& c : extra_cases()) tested.insert(c.folder);
  const std::string readme = read(kExtra / "README.md");
  std::size_t folders = 0;
  for (const auto& entry : fs::directory_iterator(kExtra)) {
    if (!entry.is_directory()) continue;
    ++folders;
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(tested.count(name), 1u) << name << " has no test case";
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name << " not in README.md";
    EXPECT_TRUE(fs::exists(entry.path() / "domain.pddl")) << name;
    EXPECT_TRUE(fs::exists(entry.path() / "p01.pddl")) << name;
  }
  EXPECT_GE(folders, 10u);
}

TEST(IpcExtraFolder, OptimalCostsOfTheSmallestProblems) {
  // A* + LM-cut; the values were checked by hand (barman: grasp, fill, pour, clean, fill,
  // pour, leave, grasp the shaker, shake, pour into the second shot = 1+10+1+1+10+1+1+1+1+1)
  // and agree with A* + hmax.
  const std::vector<std::pair<std::string, Cost>> expected = {
      {"barman", 28}, {"pegsol", 3}, {"transport", 81}, {"floortile", 26}, {"parking", 9}};
  for (const auto& [folder, cost] : expected) {
    const PlanningProblem problem = load_files((kExtra / folder / "domain.pddl").string(),
                                               (kExtra / folder / "p01.pddl").string());
    SolveOptions options;
    options.search.algorithm = SearchAlgorithm::AStar;
    options.search.heuristic = HeuristicKind::LmCut;
    const SolveResult result = solve(problem, options);
    ASSERT_EQ(result.status, SearchStatus::Solved) << folder;
    EXPECT_EQ(result.plan.cost, cost) << folder;
    EXPECT_TRUE(validate(problem, result.plan.steps).valid) << folder;
  }
}

// ---------------------------------------------------------------------------------------
// ADL constructs in an otherwise STRIPS domain: "not supported: ..." at the construct.

const char* const kZenoProblem = R"((define (problem z) (:domain zeno)
  (:objects plane1 - aircraft person1 - person city0 city1 - city fl0 fl1 - flevel)
  (:init (at plane1 city0) (at person1 city0) (fuel-level plane1 fl1) (next fl0 fl1))
  (:goal (at person1 city1))))";

// The zenotravel board action with `precondition` and `effect` put in; everything else
// STRIPS. Line 5 holds the precondition, line 6 the effect.
std::string zeno_with(const std::string& requirements, const std::string& precondition,
                      const std::string& effect, const std::string& extra = "") {
  return "(define (domain zeno)\n"
         "  (:requirements :typing " +
         requirements +
         ")\n"
         "  (:types aircraft person city flevel)\n"
         "  (:predicates (at ?x - (either person aircraft) ?c - city) (in ?p - person ?a - "
         "aircraft) (fuel-level ?a - aircraft ?l - flevel) (next ?l1 ?l2 - flevel))\n"
         "  (:action board :parameters (?p - person ?a - aircraft ?c - city) :precondition " +
         precondition +
         "\n"
         "    :effect " +
         effect +
         ")\n"
         "  (:action debark :parameters (?p - person ?a - aircraft ?c - city)\n"
         "    :precondition (and (in ?p ?a) (at ?a ?c)) :effect (and (not (in ?p ?a)) (at ?p "
         "?c)))\n"
         "  (:action fly :parameters (?a - aircraft ?c1 ?c2 - city ?l1 ?l2 - flevel)\n"
         "    :precondition (and (at ?a ?c1) (fuel-level ?a ?l1) (next ?l2 ?l1))\n"
         "    :effect (and (not (at ?a ?c1)) (at ?a ?c2) (not (fuel-level ?a ?l1)) (fuel-level ?a "
         "?l2)))" +
         extra + ")\n";
}

const std::string kBoardPre = "(and (at ?p ?c) (at ?a ?c))";
const std::string kBoardEff = "(and (not (at ?p ?c)) (in ?p ?a))";

grammar::Diagnostic first_error(const std::string& domain) {
  try {
    ground(load_strings(domain, kZenoProblem));
  } catch (const grammar::ParseError& error) {
    return error.first();
  }
  ADD_FAILURE() << "no error";
  return {};
}

TEST(IpcExtraErrors, TheStripsVariantSolves) {
  const PlanningProblem problem = load_strings(zeno_with("", kBoardPre, kBoardEff), kZenoProblem);
  const SolveResult result = solve(problem);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  EXPECT_EQ(result.plan.steps.size(), 3u);
  EXPECT_TRUE(validate(problem, result.plan.steps).valid);
}

TEST(IpcExtraErrors, ConstructsOutsideTheFragmentAreRefusedAtTheirLocation) {
  struct Unsupported {
    std::string name, precondition, effect, extra, message;
    std::uint32_t line, column;
  };
  const std::vector<Unsupported> table = {
      {"numeric comparison", "(and (at ?p ?c) (> (fuel-level ?a ?c) 0))", kBoardEff, "",
       "not supported: numeric comparison '>'", 5, 99},
  };
  for (const Unsupported& entry : table) {
    SCOPED_TRACE(entry.name);
    const std::string domain = zeno_with(":adl", entry.precondition, entry.effect, entry.extra);
    const grammar::Diagnostic d = first_error(domain);
    EXPECT_EQ(d.message.rfind(entry.message, 0), 0u) << d.message;
    EXPECT_EQ(d.location.line, entry.line) << grammar::render(d, domain);
    EXPECT_EQ(d.location.column, entry.column) << grammar::render(d, domain);
  }
}

// The ADL variants of board: each is translated, solved, and its plan valid.
TEST(IpcExtraErrors, AdlVariantsSolveWithValidPlans) {
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"(and (at ?p ?c) (at ?a ?c) (forall (?q - person) (not (in ?q ?a))))", kBoardEff},
      {"(and (at ?a ?c) (exists (?q - person) (at ?q ?c)) (at ?p ?c))", kBoardEff},
      {"(and (at ?p ?c) (or (at ?a ?c) (in ?p ?a)))", kBoardEff},
      {"(and (at ?p ?c) (imply (at ?p ?c) (at ?a ?c)))", kBoardEff},
      {"(and (at ?p ?c) (not (and (in ?p ?a) (at ?p ?c))) (at ?a ?c))", kBoardEff},
      {kBoardPre, "(and (in ?p ?a) (when (at ?a ?c) (not (at ?p ?c))))"},
      {kBoardPre, "(and (in ?p ?a) (forall (?q - person) (when (= ?q ?p) (not (at ?q ?c)))))"},
  };
  for (const auto& [precondition, effect] : variants) {
    SCOPED_TRACE(precondition + " / " + effect);
    const PlanningProblem problem =
        load_strings(zeno_with(":adl", precondition, effect), kZenoProblem);
    const SolveResult result = solve(problem);
    ASSERT_EQ(result.status, SearchStatus::Solved);
    EXPECT_EQ(result.plan.steps.size(), 3u);
    EXPECT_TRUE(validate(problem, result.plan.steps).valid);
  }
}

TEST(IpcExtraErrors, AdlRequirementWithOnlyStripsUsedIsAccepted) {
  // Declaring more than is used is not an error (IPC files often say :adl); only what is
  // used decides.
  const PlanningProblem problem =
      load_strings(zeno_with(":adl", kBoardPre, kBoardEff), kZenoProblem, {true});
  EXPECT_TRUE(problem.warnings.empty());
  EXPECT_EQ(solve(problem).status, SearchStatus::Solved);
}

// ---------------------------------------------------------------------------------------
// STRIPS details that the IPC domains of pddl/ipc-extra rely on, in small form.

TEST(IpcExtraStrips, EqualityConstantsAndZeroParameterActions) {
  const std::string domain = R"((define (domain details)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types thing)
  (:constants home - thing)
  (:predicates (pair ?x ?y - thing) (moved ?x - thing) (armed) (done))
  (:action pair-self :parameters (?x ?y - thing) :precondition (= ?x ?y) :effect (pair ?x ?y))
  (:action move :parameters (?x - thing)
    :precondition (and (not (= ?x home)) (not (moved ?x)) (armed)) :effect (moved ?x))
  (:action arm :parameters () :precondition (not (armed)) :effect (armed))
  (:action finish :precondition (armed) :effect (and (done) (not (armed))))))";
  const PlanningProblem problem = load_strings(domain, R"((define (problem p) (:domain DETAILS)
  (:objects A b - thing)
  (:init)
  (:goal (and (pair a a) (pair home home) (moved b) (done) (not (armed)) (not (moved home))))))");
  const SolveResult result = solve(problem);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  EXPECT_TRUE(validate(problem, result.plan.steps).valid);
  for (const PlanStep& step : result.plan.steps) {
    if (step.name == "pair-self") {
      EXPECT_EQ(step.arguments[0], step.arguments[1]);
    }
    if (step.name == "move") {
      EXPECT_NE(step.arguments[0], "home");
    }
  }
  // (pair a b) needs a = b: unreachable already in the relaxation.
  const PlanningProblem unreachable =
      load_strings(domain,
                   "(define (problem q) (:domain details) (:objects a b - thing) (:init)"
                   " (:goal (pair a b)))");
  GroundingStatistics statistics;
  statistics = ground(unreachable).statistics;
  EXPECT_FALSE(statistics.goal_relaxed_reachable);
}

TEST(IpcExtraStrips, ObjectObjectIsAcceptedAndTypesRedeclaredWithANewParentMerge) {
  const PlanningProblem problem = load_strings(R"((define (domain t)
  (:requirements :typing)
  (:types object car - object area - object storearea - area area - surface surface)
  (:predicates (on ?c - car ?s - surface) (parked ?c - car))
  (:action park :parameters (?c - car ?s - storearea) :precondition (on ?c ?s)
    :effect (parked ?c))))",
                                               R"((define (problem p) (:domain t)
  (:objects c - car s1 - storearea)
  (:init (on c s1))
  (:goal (parked c))))");
  const SolveResult result = solve(problem);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  EXPECT_EQ(to_ipc_plan(result.plan), "(park c s1)\n; cost = 1 (unit cost)\n");
}

const char* const kCostDomain = R"((define (domain roads)
  (:requirements :typing :action-costs)
  (:types loc)
  (:predicates (at ?l - loc) (road ?a ?b - loc))
  (:functions (road-length ?a ?b - loc) - number (total-cost) - number)
  (:action drive :parameters (?a ?b - loc) :precondition (and (at ?a) (road ?a ?b))
    :effect (and (not (at ?a)) (at ?b) (increase (total-cost) (road-length ?a ?b))))))";

TEST(IpcExtraStrips, CostsFromAStaticFunction) {
  const PlanningProblem problem = load_strings(kCostDomain, R"((define (problem p) (:domain roads)
  (:objects x y z - loc)
  (:init (at x) (road x y) (road y z) (road x z)
         (= (road-length x y) 2) (= (road-length y z) 3) (= (road-length x z) 9)
         (= (road-length x y) 2) (= (total-cost) 0))
  (:goal (at z))
  (:metric minimize (total-cost))))");
  SolveOptions options;
  options.search.algorithm = SearchAlgorithm::AStar;
  options.search.heuristic = HeuristicKind::LmCut;
  const SolveResult result = solve(problem, options);
  ASSERT_EQ(result.status, SearchStatus::Solved);
  EXPECT_EQ(result.plan.cost, 5);
  EXPECT_EQ(validate(problem, result.plan.steps).cost, 5);
}

TEST(IpcExtraStrips, TwoDifferentInitialValuesOfAFunctionAreAnError) {
  const std::string problem_text = R"((define (problem p) (:domain roads)
  (:objects x y - loc)
  (:init (at x) (road x y) (= (road-length x y) 2)
         (= (road-length x y) 4) (= (total-cost) 0))
  (:goal (at y))
  (:metric minimize (total-cost))))";
  try {
    ground(load_strings(kCostDomain, problem_text));
    FAIL() << "no error";
  } catch (const grammar::ParseError& error) {
    const auto& d = error.first();
    EXPECT_EQ(d.location.line, 4u);
    EXPECT_EQ(d.location.column, 10u);
    EXPECT_EQ(d.message, "two initial values for (road-length x y): 2 (at 3:28) and 4");
  }
}

}  // namespace
}  // namespace lookahead::planner
