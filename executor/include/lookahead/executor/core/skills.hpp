#pragma once
// Skills: what a domain binding turns a planned action into, and what the world executes.
//
// The fruit task needs one skill, pick-and-place: take an object from where it is (on the
// table, or the top of a container's stack) and put it somewhere (into a container, on a free
// table spot). The outcome says honestly what happened: a failed grasp (the gripper load never
// rose), an unreachable object (no inverse-kinematics solution for the safe-zone motion), a
// servo error. The loop never assumes success; it observes again.
//
// Exceptions: WorldError (defined here) for a world that cannot act at all; a failed skill is a
//  SkillOutcome, not an exception.

#include <stdexcept>
#include <string>
#include <vector>

#include "lookahead/executor/core/observation.hpp"

namespace lookahead::executor {

struct SkillCall {
  std::string skill;           // "pick-place"
  std::string object;          // the object moved ("apple1")
  std::string object_class;    // its perception class ("apple")
  Point3 from;                 // where it is now (grasp point: its centre)
  Point3 to;                   // where its centre goes
  std::string to_container;    // non-empty when `to` is inside a container ("basket1")
  std::string from_container;  // non-empty when it is taken out of a container
  Point3 grasp_axis;           // the object's long axis (the fingers close across it); 0: any
  int attempt = 1;             // 1 + earlier failed grasps of this object (retries move the pose)
};

enum class SkillStatus {
  succeeded,
  grasp_failed,    // the gripper closed without reaching the grasp load
  unreachable,     // no safe-zone motion reaches the pick or place point
  hardware_error,  // servo error, timeout, lost connection
};
const char* to_string(SkillStatus status);

struct SkillOutcome {
  SkillStatus status = SkillStatus::succeeded;
  std::string message;          // why it failed, for people and the trace
  double motion_seconds = 0.0;  // time the motion took (simulated or real)
  bool ok() const { return status == SkillStatus::succeeded; }
};

class SkillExecutor {
 public:
  virtual ~SkillExecutor() = default;
  virtual SkillOutcome execute(const SkillCall& call) = 0;
};

// A world that cannot be observed or driven at all (a file missing, the simulator gone).
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lookahead::executor
