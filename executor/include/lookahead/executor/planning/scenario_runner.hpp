#pragma once
// One scripted scenario end to end: the table world from the scenario and seed, the fruit
// binding from its data file, the planner library, the chosen world (fake or simulation), the
// run-lookahead loop, and the ground-truth check at the end. The `executor run` command and
// the end-to-end tests both go through here.
//
// Exceptions: run_scenario throws as it says below.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lookahead/executor/core/run_lookahead.hpp"
#include "lookahead/executor/core/scenario.hpp"
#include "lookahead/executor/core/table_world.hpp"
#include "lookahead/planner/search.hpp"

namespace lookahead::executor {

enum class WorldKind {
  fake,        // perfect perception, instant motion (fake_world.hpp)
  simulation,  // rendered frames, colour detector, localiser, IK, arm driver on the pty simulator
};
const char* to_string(WorldKind kind);
bool simulation_available();  // false in builds without the robot libraries

struct ScenarioRunOptions {
  std::string scenario = "basic";
  std::uint32_t seed = 1;
  std::optional<Layout> layout;  // unset: the seed's layout
  planner::SearchOptions search;
  WorldKind world = WorldKind::fake;
  std::string data_dir = default_data_dir();
  std::string binding_file = "executor/bindings/fruit-stacking.json";  // relative to data_dir
  std::string domain_file;  // when set, replaces the domain the binding file names
  RunOptions run;
  StepObserver* observer = nullptr;
};

struct ScenarioRunResult {
  Scenario scenario;
  RunResult run;
  FruitGoalCheck world;             // ground truth at the end
  std::vector<std::string> events;  // disturbances as they happened
  std::vector<std::string> belief;  // the executor's believed basket stack, bottom first
  std::vector<std::string> notes;   // how the world was built (for the log)
};

// Throws std::invalid_argument (unknown scenario), BindingError (bad binding file),
// grammar::ParseError (bad domain), WorldError (the simulation could not start).
ScenarioRunResult run_scenario(const ScenarioRunOptions& options);

}  // namespace lookahead::executor
