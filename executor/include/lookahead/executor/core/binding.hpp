#pragma once
// A domain binding: what ties a PDDL domain to the world the executor sees and acts in.
//
// The run-lookahead loop knows nothing about fruit: it asks the binding to
//  - turn an observation into the objects, the symbolic state and the goal (state estimation,
//    including a belief for what cannot be seen, e.g. a basket's contents);
//  - turn a planned action into a skill call (with the continuous positions it keeps outside
//    the planning state);
//  - learn from the outcome of a skill (belief update on success);
//  - take an object out of the problem when the loop gives up on it (exclude), if it can.
// A new task is a new binding (often just a new data file for TableStackBinding); the loop
// does not change.
//
// Exceptions: BindingError, from skill_for() and, for a binding that cannot estimate, from
//  estimate(); run_lookahead turns both into a world-error result.

#include <optional>
#include <string>
#include <vector>

#include "lookahead/executor/core/observation.hpp"
#include "lookahead/executor/core/skills.hpp"
#include "lookahead/executor/core/symbolic.hpp"

namespace lookahead::executor {

// An object the binding excluded from the problem, with the reason (e.g. out of reach).
struct ExcludedObject {
  std::string name;
  std::string reason;
  bool operator==(const ExcludedObject&) const = default;
};

// The binding's estimate after one observation.
struct Estimate {
  std::vector<SymbolicObject> objects;  // objects of the planning problem (sorted by name)
  SymbolicState state;                  // true atoms
  std::vector<Atom> goal;               // conjunctive goal over `objects`
  // What changed since the previous estimate, for the step log and the trace.
  std::vector<std::string> appeared;     // objects seen for the first time
  std::vector<std::string> disappeared;  // objects no longer seen where they must be visible
  std::vector<std::string> moved;        // objects whose position changed (no replanning)
  std::vector<ExcludedObject> excluded;  // out of the problem
  std::vector<std::string> readmitted;   // left out before, back in the problem: seen moved
};

class BindingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DomainBinding {
 public:
  virtual ~DomainBinding() = default;
  virtual std::string name() const = 0;
  // The PDDL domain the planner uses (path or text, see PlannerConfig of the adapter).
  virtual std::string domain_path() const = 0;
  // Updates the tracked objects from `observation` and returns the estimate.
  virtual Estimate estimate(const Observation& observation) = 0;
  // The skill that carries out `action`; throws BindingError when the action has no skill.
  virtual SkillCall skill_for(const GroundAction& action) const = 0;
  // Called after the skill ran. On success the binding updates its belief (e.g. pushes the
  // object onto the container's stack).
  virtual void record_outcome(const GroundAction& action, const SkillCall& call,
                              const SkillOutcome& outcome) = 0;
  // Takes an object out of the problem for good (its grasps kept failing, or no motion
  // reached it), with the reason; the loop then goes on with the others. False when the
  // binding cannot, e.g. for an object other objects stand on (the loop stops, naming it).
  virtual bool exclude(const std::string& object, const std::string& reason) {
    (void)object;
    (void)reason;
    return false;
  }
  // The last known position of an object (for the trace), if it is tracked.
  virtual std::optional<Point3> position_of(const std::string& object) const = 0;
};

}  // namespace lookahead::executor
