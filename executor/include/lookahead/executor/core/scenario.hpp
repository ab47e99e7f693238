#pragma once
// The scripted scenarios of the fruit task (issue 8): what is on the table, which
// disturbance happens when, and what the run must end with. Everything random is drawn from
// the seed: number, kinds and places of fruit and the timing of disturbances; any seed works.
//
//   basic                 3-4 fruit, no disturbance
//   moved                 a fruit on the table is moved mid-plan (no replanning needed)
//   added                 a fruit is added mid-plan
//   removed               a fruit is taken away mid-plan
//   banana-after-apples   apples only; once they are all in the basket a banana appears
//   occluded              a fruit is hidden behind another until the front one is moved
//   slip                  one grasp slips
//   unreachable           one fruit lies out of the arm's reach
//   impossible            the goal also asks for a banana on an apple (never well placed)
//
// Each scenario's fruit lie in a layout (layout.hpp): spread, or with one pair of touching
// fruit. Unless one is asked for, the seed chooses it (layout_for_seed). In `occluded` the
// pair is made of the fruit other than the hidden and the front one, when there are two.
//
// Exceptions: make_scenario and scenario_description throw std::invalid_argument for an unknown
//  name.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lookahead/executor/core/layout.hpp"
#include "lookahead/executor/core/run_lookahead.hpp"
#include "lookahead/executor/core/symbolic.hpp"
#include "lookahead/executor/core/table_world.hpp"

namespace lookahead::executor {

struct ScenarioFruit {
  std::string object_class;
  Point3 position;
  double yaw = 0.0;
};

struct ScenarioExpectation {
  RunStatus status = RunStatus::goal_reached;
  std::optional<int> replans;      // when the scenario determines it
  std::optional<int> max_replans;  // at most this many
  int unreachable_objects = 0;     // objects that must be reported out of reach
};

struct Scenario {
  std::string name;
  std::string description;
  std::uint32_t seed = 1;
  std::vector<ScenarioFruit> fruit;
  std::vector<Disturbance> disturbances;
  std::vector<std::pair<int, int>> occlusions;  // (hidden, front) indices into `fruit`
  std::vector<Atom> extra_goal;                 // given to the binding (impossible)
  bool wooden_table = false;                    // the simulation draws a wooden top
  Layout layout = Layout::spread;
  ScenarioExpectation expected;
};

std::vector<std::string> scenario_names();
std::string scenario_description(const std::string& name);
// Throws std::invalid_argument for an unknown name. Without `layout`, the seed's layout.
Scenario make_scenario(const std::string& name, std::uint32_t seed,
                       std::optional<Layout> layout = std::nullopt);
// The ground truth of the scenario's table, disturbances and occlusions installed.
TableWorld build_world(const Scenario& scenario);

}  // namespace lookahead::executor
