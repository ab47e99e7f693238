#pragma once
// Run-lookahead with execution monitoring (thesis Algorithm 2.2, Section 5.2.2, Fig. 5.9).
//
//   observe -> estimate (binding) -> goal holds? stop
//           -> observed == predicted by the current plan? keep the plan : replan
//           -> no plan? stop with the planner's reason
//           -> first action -> skill -> outcome (belief update) -> observe ...
//
// The plan is kept while every observation equals the state it predicted: a fruit moved on the
// table changes only its position (outside the symbolic state) and costs no replanning. Any
// other difference (an object appeared or vanished, a skill failed, the goal changed) replans
// from the observed state. A failed grasp is always followed by a new observation and
// estimate before the retry, and the binding never repeats a failed grasp pose unchanged.
// An object whose grasps fail `max_attempts_per_action` times in a row, or that no motion
// reaches twice, leaves the problem with that reason (DomainBinding::exclude) and the loop
// goes on with the others; the run then ends with exit 12 (grasps) or 11 (reach) naming it,
// or 10 when no plan remains without it. When the binding cannot leave it out (an object in
// the basket), the run ends at once with that exit code, naming it. `max_steps` actions
// without reaching the goal end the run too. The loop's memory between steps is an
// ExecutionMonitor (execution_monitor.hpp).
//
//   RunResult r = run_lookahead(binding, planner, camera, arm, options);
//   return exit_code(r.status);
//
// Every step is reported to the StepObserver (the step log and the JSON-lines trace use it).
//
// Exceptions: none: errors of the world, the binding and the planner end the run with a status
//  and a reason.

#include <functional>
#include <string>
#include <vector>

#include "lookahead/executor/core/binding.hpp"
#include "lookahead/executor/core/observation.hpp"
#include "lookahead/executor/core/skills.hpp"
#include "lookahead/executor/core/task_planner.hpp"

namespace lookahead::executor {

enum class RunStatus {
  goal_reached,         // exit 0
  no_plan,              // exit 10: the planner proved the goal unreachable from the state
  objects_unreachable,  // exit 11: the reachable objects are done, some could not be reached
  action_failed,        // exit 12: grasps of an object kept failing (it is named); the rest done
  planner_gave_up,      // exit 13: incomplete search exhausted or a planner limit hit
  step_limit,           // exit 20: max_steps actions without reaching the goal
  world_error,          // exit 40: the world could not be observed or driven
};
const char* to_string(RunStatus status);
int exit_code(RunStatus status);

struct RunOptions {
  int max_steps = 200;
  int max_attempts_per_action = 3;
};

// Time per phase of one step, seconds.
struct PhaseTimes {
  double detection = 0.0;
  double localisation = 0.0;
  double estimation = 0.0;
  double planning = 0.0;  // 0 when the plan was kept
  double motion = 0.0;
};

// Everything about one step of the loop: what was seen, what was expected, what was done.
struct StepRecord {
  int step = 0;  // 0-based; one per executed action (plus a final check)
  Observation observation;
  Estimate estimate;
  bool had_expectation = false;  // false before the first action
  SymbolicState expected;        // predicted by the plan for this observation
  StateDifference difference;    // expected vs estimated
  bool goal_changed = false;     // the goal differs from the one the plan was made for
  bool replanned = false;
  std::string replan_reason;       // "first plan", "state differs", "action failed", ...
  std::string excluded_now;        // an object left out at this step, and why
  std::vector<GroundAction> plan;  // the plan (remaining steps) after this step's decision
  PlanningResult planning;         // the planner's answer when it was asked
  bool acted = false;              // false on the final step (goal check or failure)
  GroundAction action;
  SkillCall skill;
  SkillOutcome outcome;
  PhaseTimes times;
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const StepRecord& record) = 0;
};

struct RunResult {
  RunStatus status = RunStatus::world_error;
  std::string reason;  // for people: why the run ended
  int actions = 0;     // actions executed (successful or not)
  int failed_actions = 0;
  int plans = 0;    // planner calls
  int replans = 0;  // planner calls after the first
  std::vector<ExcludedObject> excluded;
  Estimate final_estimate;
  std::vector<StepRecord> steps;  // kept when RunOptions asks (always, runs are short)
};

RunResult run_lookahead(DomainBinding& binding, TaskPlanner& planner, ObservationSource& camera,
                        SkillExecutor& arm, const RunOptions& options = {},
                        StepObserver* observer = nullptr);

}  // namespace lookahead::executor
