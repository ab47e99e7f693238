#pragma once
// The run-lookahead loop's memory between steps: the current plan and its cursor, the state
// the plan predicts for the next observation, the goal and objects it was made for, and the
// grasp failures per object. `decide_replan` says whether (and why) the plan must be replaced
// after an observation; `record_action` advances it after a skill ran.
//
// Failures are counted per object, not per action: after a failed grasp the loop looks again
// and replans, so the retry may be a different ground action on the same object. Grasp
// failures and "no motion reaches it" reports are counted apart: the first give up after
// RunOptions::max_attempts_per_action, the second after kUnreachableReports (a motion search
// can fail once on a busy machine or a badly placed estimate).
//
// Exceptions: none but std::bad_alloc.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lookahead/executor/core/binding.hpp"
#include "lookahead/executor/core/skills.hpp"
#include "lookahead/executor/core/task_planner.hpp"

namespace lookahead::executor {

struct StepRecord;

class ExecutionMonitor {
 public:
  // Fills the record's expectation, difference and goal-changed fields for `estimate`.
  void compare(const Estimate& estimate, StepRecord& record) const;
  // Why the plan must be replaced now ("first plan", "action failed: ..."), empty to keep it.
  std::string decide_replan(const StepRecord& record) const;
  void adopt(const std::vector<PlannedStep>& plan, const Estimate& estimate);
  void drop_plan();
  const GroundAction& next_action() const { return plan_[next_].action; }
  std::vector<GroundAction> remaining() const;
  // After the skill of next_action() ran with `outcome` on `object`.
  void record_action(const std::string& object, const SkillOutcome& outcome);

  static constexpr int kUnreachableReports = 2;
  struct Failures {
    std::string object;
    int count = 0;        // grasps that failed
    int unreachable = 0;  // skills that found no motion to it
    std::string last_message;
    bool out_of_reach() const { return unreachable >= kUnreachableReports; }
  };
  // An object whose grasps failed `limit` times, or that was out of reach
  // kUnreachableReports times, since its last success; if any.
  std::optional<Failures> exhausted(int limit) const;
  void forget(const std::string& object) { failures_.erase(object); }
  bool last_failed() const { return last_failed_; }

 private:
  std::vector<PlannedStep> plan_;
  std::size_t next_ = 0;
  bool have_plan_ = false;
  std::vector<Atom> plan_goal_;
  std::vector<SymbolicObject> plan_objects_;
  bool have_expectation_ = false;
  SymbolicState expected_;
  bool last_failed_ = false;
  std::string last_failure_;
  std::map<std::string, Failures> failures_;
};

}  // namespace lookahead::executor
