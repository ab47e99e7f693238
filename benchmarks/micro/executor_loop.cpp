// Executor micro-benchmarks (issue 8 targets):
//  - BM_PerceptionToDecision: one step of the loop's thinking on a simulated frame: colour
//    detection + localisation (as the SimWorld reports them) + state estimation + replanning,
//    manual time (rendering the synthetic frame is the world's cost, not the executor's);
//    target < 50 ms (thesis: 29 s).
//  - BM_Replan/N: building, grounding and solving the fruit task with N fruit on the table and
//    an empty basket; targets < 1 ms for 3 fruit and < 100 ms for 20.

#include <benchmark/benchmark.h>

#include <random>

#include "lookahead/executor/core/scenario.hpp"
#include "lookahead/executor/core/table_stack_binding.hpp"
#include "lookahead/executor/planning/planner_adapter.hpp"
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
#include "lookahead/executor/sim/sim_world.hpp"
#endif

namespace lookahead::executor {
namespace {

TableStackConfig fruit_config() {
  return load_table_stack_config(
      std::string(LOOKAHEAD_SOURCE_DIR) + "/executor/bindings/fruit-stacking.json",
      LOOKAHEAD_SOURCE_DIR);
}

PlanningRequest table_of(int fruit, std::uint32_t seed) {
  std::mt19937 rng(seed);
  PlanningRequest request;
  request.objects.push_back({"basket1", "basket"});
  request.state.insert(Atom{"empty", {"basket1"}});
  for (int i = 0; i < fruit; ++i) {
    const bool banana = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
    const std::string name = (banana ? "banana" : "apple") + std::to_string(i + 1);
    request.objects.push_back({name, banana ? "banana" : "apple"});
    request.state.insert(Atom{"on-table", {name}});
    request.goal.push_back(Atom{"well-placed", {name}});
  }
  return request;
}

void BM_Replan(benchmark::State& state) {
  LibraryPlanner planner(fruit_config().domain_path);
  const PlanningRequest request = table_of(static_cast<int>(state.range(0)), 7);
  std::size_t steps = 0;
  for (auto _ : state) {
    const PlanningResult result = planner.plan(request);
    if (result.status != PlanningStatus::solved) state.SkipWithError("no plan");
    steps = result.steps.size();
    benchmark::DoNotOptimize(steps);
  }
  state.counters["plan_length"] = static_cast<double>(steps);
}
BENCHMARK(BM_Replan)->Arg(3)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

#if LOOKAHEAD_EXECUTOR_HAVE_SIM
void BM_PerceptionToDecision(benchmark::State& state) {
  const Scenario scenario = make_scenario("basic", 3);
  TableWorld world = build_world(scenario);
  SimWorldOptions options;
  options.data_dir = LOOKAHEAD_SOURCE_DIR;
  SimWorld sim(world, options);
  const TableStackConfig config = fruit_config();
  LibraryPlanner planner(config.domain_path);
  double detection = 0, localisation = 0, thinking = 0;
  for (auto _ : state) {
    const Observation observation = sim.observe();  // renders (not timed), detects, localises
    const auto start = std::chrono::steady_clock::now();
    TableStackBinding binding(config);  // fresh: every step estimates and replans from scratch
    const Estimate estimate = binding.estimate(observation);
    const PlanningResult plan = planner.plan({estimate.objects, estimate.state, estimate.goal});
    benchmark::DoNotOptimize(plan.steps.size());
    const double rest =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    detection += observation.detection_seconds;
    localisation += observation.localisation_seconds;
    thinking += rest;
    state.SetIterationTime(observation.detection_seconds + observation.localisation_seconds + rest);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["detection_ms"] = 1e3 * detection / n;
  state.counters["localisation_ms"] = 1e3 * localisation / n;
  state.counters["estimate_plan_ms"] = 1e3 * thinking / n;
}
BENCHMARK(BM_PerceptionToDecision)->UseManualTime()->Iterations(30)->Unit(benchmark::kMillisecond);
#endif

}  // namespace
}  // namespace lookahead::executor

BENCHMARK_MAIN();
