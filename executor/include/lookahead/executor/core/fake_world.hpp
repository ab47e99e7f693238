#pragma once
// A pure-C++ world for the loop: perfect perception of the table (seeded millimetre noise),
// instant pick-and-place with a reach limit, scripted disturbances and slips from the
// TableWorld. No camera, no kinematics: it tests the loop and the binding alone, fast.
//
// Exceptions: as table_world.hpp.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "lookahead/executor/core/observation.hpp"
#include "lookahead/executor/core/skills.hpp"
#include "lookahead/executor/core/table_world.hpp"

namespace lookahead::executor {

struct FakeWorldOptions {
  double reach_min = 0.12, reach_max = 0.40;  // planar radius the gripper can reach, m
  double noise_sigma = 0.002;                 // position noise of observations, m
  double grasp_tolerance = 0.03;              // a fruit centre this close to the grasp point
  double speed = 0.25;                        // m/s of the simulated motion (for timings)
  std::uint32_t seed = 1;
};

class FakeWorld : public ObservationSource, public SkillExecutor {
 public:
  FakeWorld(TableWorld& world, FakeWorldOptions options = {});
  Observation observe() override;
  SkillOutcome execute(const SkillCall& call) override;
  // Disturbance events so far, one line each.
  const std::vector<std::string>& events() const { return events_; }
  int actions() const { return actions_; }

 private:
  TableWorld& world_;
  FakeWorldOptions options_;
  std::mt19937 rng_;
  std::vector<std::string> events_;
  int actions_ = 0;
};

}  // namespace lookahead::executor
