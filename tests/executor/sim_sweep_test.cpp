// A CI-sized sweep in the simulation: every scenario on several seeds (plain and wooden tops,
// the seeds whose touching bananas used to merge), each run judged against its scenario's
// expectation; a failure names the scenario and the seed.

#include <gtest/gtest.h>

#include <cstdlib>

#include "lookahead/executor/sweep.hpp"

namespace lookahead::executor {
namespace {

#if LOOKAHEAD_EXECUTOR_HAVE_SIM
TEST(SimSweep, EveryScenarioOnSeveralSeeds) {
  // Motion planning has wall-clock IK budgets; under the sanitizers' slow-down reachable
  // points run out of budget and are reported out of reach. The Release stage runs this sweep.
  if (std::getenv("LOOKAHEAD_SANITIZED") != nullptr) {
    GTEST_SKIP() << "wall-clock IK budgets do not hold under the sanitizers";
  }
  SweepOptions options;
  options.seeds = {4, 8, 13};
  options.world = WorldKind::simulation;
  options.data_dir = LOOKAHEAD_SOURCE_DIR;
  options.jobs = 9;  // the simulated servos mostly wait; the frames are rendered one at a time each
  const std::vector<SweepRun> runs = run_sweep(options);
  EXPECT_EQ(runs.size(), scenario_names().size() * options.seeds.size());
  for (const SweepRun& run : runs) {
    EXPECT_TRUE(run.right) << format_sweep_line(run);
  }
}
#endif

TEST(Sweep, ParsesSeedLists) {
  EXPECT_EQ(parse_seed_list("1-3,7"), (std::vector<std::uint32_t>{1, 2, 3, 7}));
  EXPECT_THROW(parse_seed_list("5-2"), std::invalid_argument);
  EXPECT_THROW(parse_seed_list("x"), std::invalid_argument);
}

TEST(Sweep, FakeWorldSweepIsRightAndTabled) {
  SweepOptions options;
  options.seeds = {1, 2};
  options.world = WorldKind::fake;
  options.data_dir = LOOKAHEAD_SOURCE_DIR;
  const std::vector<SweepRun> runs = run_sweep(options);
  for (const SweepRun& run : runs) EXPECT_TRUE(run.right) << format_sweep_line(run);
  const std::string table = format_sweep_table(runs);
  EXPECT_NE(table.find("basic"), std::string::npos);
  EXPECT_NE(table.find("18/18"), std::string::npos) << table;
}

}  // namespace
}  // namespace lookahead::executor
