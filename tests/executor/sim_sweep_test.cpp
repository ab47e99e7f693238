// A CI-sized sweep in the simulation: every scenario on several seeds (plain and wooden tops,
// pair layouts and a spread table), each run judged against its scenario's expectation; a
// failure names the scenario and the seed.

#include <gtest/gtest.h>

#include "lookahead/executor/planning/sweep.hpp"
#include "../sanitized_run.hpp"

namespace lookahead::executor {
namespace {

#if LOOKAHEAD_EXECUTOR_HAVE_SIM
TEST(SimSweep, EveryScenarioOnSeveralSeeds) {
  // The IK searches are bounded by restarts, not by time (SimWorldOptions::ik_restarts), so a
  // run ends the same way under the sanitizers' slow-down; there the sweep takes one of the
  // seeds, for time, with every check. Seeds: 4 touching fruit on a wooden top, 5 bananas side
  // by side, 9 a fruit partly behind another, 12 spread on a wooden top.
  SweepOptions options;
  options.seeds = test_support::sanitized_run() ? std::vector<std::uint32_t>{9}
                                                : std::vector<std::uint32_t>{4, 5, 9, 12};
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
