// Plan, cursor, expectation and failure streaks of the run-lookahead loop.
#include "lookahead/executor/core/execution_monitor.hpp"

#include "lookahead/executor/core/run_lookahead.hpp"

namespace lookahead::executor {

void ExecutionMonitor::compare(const Estimate& estimate, StepRecord& record) const {
  record.had_expectation = have_expectation_;
  if (have_expectation_) {
    record.expected = expected_;
    record.difference = difference(expected_, estimate.state);
  }
  record.goal_changed =
      have_plan_ && (estimate.goal != plan_goal_ || estimate.objects != plan_objects_);
}

std::string ExecutionMonitor::decide_replan(const StepRecord& record) const {
  if (!have_plan_) return "first plan";
  if (last_failed_) return "action failed: " + last_failure_ + "; looked again";
  if (record.goal_changed) return "objects or goal changed";
  if (!record.difference.empty()) return "observed state differs from the predicted one";
  if (next_ >= plan_.size()) return "plan finished without reaching the goal";
  return {};
}

void ExecutionMonitor::adopt(const std::vector<PlannedStep>& plan, const Estimate& estimate) {
  plan_ = plan;
  next_ = 0;
  have_plan_ = true;
  plan_goal_ = estimate.goal;
  plan_objects_ = estimate.objects;
}

void ExecutionMonitor::drop_plan() {
  plan_.clear();
  next_ = 0;
}

std::vector<GroundAction> ExecutionMonitor::remaining() const {
  std::vector<GroundAction> actions;
  for (std::size_t i = next_; i < plan_.size(); ++i) actions.push_back(plan_[i].action);
  return actions;
}

void ExecutionMonitor::record_action(const std::string& object, const SkillOutcome& outcome) {
  last_failed_ = !outcome.ok();
  if (last_failed_) {
    last_failure_ = std::string(to_string(outcome.status)) + ": " + outcome.message;
    Failures& f = failures_[object];
    f.object = object;
    const bool unreachable = outcome.status == SkillStatus::unreachable;
    ++(unreachable ? f.unreachable : f.count);
    f.last_message = unreachable ? outcome.message : last_failure_;
  } else {
    failures_.erase(object);
  }
  expected_ = plan_[next_].predicted;
  have_expectation_ = true;
  ++next_;
}

std::optional<ExecutionMonitor::Failures> ExecutionMonitor::exhausted(int limit) const {
  for (const auto& [object, f] : failures_) {
    if (f.count >= limit || f.out_of_reach()) return f;
  }
  return std::nullopt;
}

}  // namespace lookahead::executor
