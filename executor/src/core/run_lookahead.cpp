#include "lookahead/executor/core/run_lookahead.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "lookahead/executor/core/execution_monitor.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::executor {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::goal_reached:
      return "goal reached";
    case RunStatus::no_plan:
      return "no plan";
    case RunStatus::objects_unreachable:
      return "objects unreachable";
    case RunStatus::action_failed:
      return "action failed";
    case RunStatus::planner_gave_up:
      return "planner gave up";
    case RunStatus::step_limit:
      return "step limit";
    case RunStatus::world_error:
      return "world error";
  }
  return "unknown";
}

int exit_code(RunStatus status) {
  switch (status) {
    case RunStatus::goal_reached:
      return 0;
    case RunStatus::no_plan:
      return 10;
    case RunStatus::objects_unreachable:
      return 11;
    case RunStatus::action_failed:
      return 12;
    case RunStatus::planner_gave_up:
      return 13;
    case RunStatus::step_limit:
      return 20;
    case RunStatus::world_error:
      return 40;
  }
  return 40;
}

namespace {

using lookahead::support::seconds_since;

std::string list_names(const std::vector<ExcludedObject>& excluded) {
  std::string text;
  for (const auto& object : excluded) {
    if (!text.empty()) text += "; ";
    text += object.name + " (" + object.reason + ")";
  }
  return text;
}

bool grasp_failures_among(const std::vector<ExcludedObject>& excluded) {
  return std::any_of(excluded.begin(), excluded.end(), [](const ExcludedObject& o) {
    return o.reason.rfind("out of reach", 0) != 0;
  });
}

// One run of the loop: the parts of a step as members, the loop's memory in the monitor.
class Run {
 public:
  Run(DomainBinding& binding, TaskPlanner& planner, ObservationSource& camera, SkillExecutor& arm,
      const RunOptions& options, StepObserver* observer)
      : binding_(binding), planner_(planner), camera_(camera), arm_(arm), options_(options),
        observer_(observer) {}

  RunResult run() {
    for (int step = 0;; ++step) {
      StepRecord record;
      record.step = step;
      if (std::optional<RunStatus> end = step_once(record)) {
        result_.status = *end;
        record.plan = monitor_.remaining();
        report(record);
        return result_;
      }
      record.plan = monitor_.remaining();
      report(record);
    }
  }

 private:
  void report(const StepRecord& record) {
    if (observer_ != nullptr) observer_->on_step(record);
    result_.steps.push_back(record);
  }

  std::optional<RunStatus> fail(RunStatus status, std::string reason) {
    result_.reason = std::move(reason);
    return status;
  }

  // Observe and estimate; nullopt on success.
  std::optional<RunStatus> look(StepRecord& record) {
    try {
      record.observation = camera_.observe();
    } catch (const WorldError& error) {
      return fail(RunStatus::world_error, std::string("observation failed: ") + error.what());
    }
    record.times.detection = record.observation.detection_seconds;
    record.times.localisation = record.observation.localisation_seconds;
    const auto start = std::chrono::steady_clock::now();
    try {
      record.estimate = binding_.estimate(record.observation);
    } catch (const BindingError& error) {
      return fail(RunStatus::world_error, std::string("state estimation failed: ") + error.what());
    }
    record.times.estimation = seconds_since(start);
    return std::nullopt;
  }

  // An object whose grasps kept failing, or that no motion reached, leaves the problem when
  // the binding allows (an object in a container does not: the stack above it names it), and
  // the state is estimated again without it; else the run ends naming it.
  std::optional<RunStatus> give_up_exhausted(StepRecord& record) {
    const auto exhausted = monitor_.exhausted(options_.max_attempts_per_action);
    if (!exhausted) return std::nullopt;
    const bool out_of_reach = exhausted->out_of_reach();
    const std::string why =
        out_of_reach ? "out of reach: " + exhausted->last_message + " (" +
                           std::to_string(exhausted->unreachable) + " times, each after looking again)"
                     : "grasp failed " + std::to_string(exhausted->count) +
                           " times, each after looking again (" + exhausted->last_message + ")";
    monitor_.forget(exhausted->object);
    if (!binding_.exclude(exhausted->object, why)) {
      return fail(out_of_reach ? RunStatus::objects_unreachable : RunStatus::action_failed,
                  exhausted->object + ": " + why + "; the binding cannot leave it out of the problem");
    }
    record.excluded_now = exhausted->object + ": " + why;
    record.estimate = binding_.estimate(record.observation);
    return std::nullopt;
  }

  std::optional<RunStatus> goal_or_limits(const StepRecord& record) {
    const Estimate& estimate = record.estimate;
    if (satisfies(estimate.state, estimate.goal)) {
      if (estimate.excluded.empty()) return fail(RunStatus::goal_reached, "the goal holds");
      const RunStatus status = grasp_failures_among(estimate.excluded) ? RunStatus::action_failed
                                                                       : RunStatus::objects_unreachable;
      return fail(status, "the goal holds for every other object; not reached: " +
                              list_names(estimate.excluded));
    }
    if (result_.actions >= options_.max_steps) {
      return fail(RunStatus::step_limit, "no goal after " + std::to_string(result_.actions) + " actions");
    }
    return std::nullopt;
  }

  std::optional<RunStatus> replan(StepRecord& record, const std::string& reason) {
    const Estimate& estimate = record.estimate;
    record.replanned = true;
    record.replan_reason = reason;
    PlanningRequest request{estimate.objects, estimate.state, estimate.goal};
    const auto start = std::chrono::steady_clock::now();
    try {
      record.planning = planner_.plan(request);
    } catch (const std::exception& error) {
      record.times.planning = seconds_since(start);
      return fail(RunStatus::world_error, std::string("planner error: ") + error.what());
    }
    record.times.planning = seconds_since(start);
    ++result_.plans;
    if (result_.plans > 1) ++result_.replans;
    if (record.planning.status != PlanningStatus::solved) {
      monitor_.drop_plan();
      const RunStatus status = record.planning.status == PlanningStatus::unsolvable
                                   ? RunStatus::no_plan
                                   : RunStatus::planner_gave_up;
      std::string why = "no plan: " + record.planning.reason;
      if (!estimate.excluded.empty()) why += "; left out: " + list_names(estimate.excluded);
      return fail(status, why);
    }
    if (record.planning.steps.empty()) {
      // Solved with an empty plan although the goal test failed: the planner and the binding
      // disagree about the state; never loop on it.
      return fail(RunStatus::world_error, "the planner found the goal true but the binding does not");
    }
    monitor_.adopt(record.planning.steps, estimate);
    return std::nullopt;
  }

  std::optional<RunStatus> act(StepRecord& record) {
    record.action = monitor_.next_action();
    try {
      record.skill = binding_.skill_for(record.action);
    } catch (const BindingError& error) {
      return fail(RunStatus::world_error, std::string("no skill: ") + error.what());
    }
    try {
      record.outcome = arm_.execute(record.skill);
    } catch (const WorldError& error) {
      return fail(RunStatus::world_error, std::string("skill failed: ") + error.what());
    }
    record.acted = true;
    record.times.motion = record.outcome.motion_seconds;
    binding_.record_outcome(record.action, record.skill, record.outcome);
    ++result_.actions;
    if (!record.outcome.ok()) ++result_.failed_actions;
    monitor_.record_action(record.skill.object, record.outcome);
    return std::nullopt;
  }

  std::optional<RunStatus> step_once(StepRecord& record) {
    if (auto end = look(record)) return end;
    if (auto end = give_up_exhausted(record)) return end;
    monitor_.compare(record.estimate, record);
    result_.final_estimate = record.estimate;
    result_.excluded = record.estimate.excluded;
    if (auto end = goal_or_limits(record)) return end;
    std::string reason = monitor_.decide_replan(record);
    if (!record.excluded_now.empty()) reason = "left out " + record.excluded_now;
    if (!reason.empty()) {
      if (auto end = replan(record, reason)) return end;
    }
    return act(record);
  }

  DomainBinding& binding_;
  TaskPlanner& planner_;
  ObservationSource& camera_;
  SkillExecutor& arm_;
  const RunOptions& options_;
  StepObserver* observer_;
  ExecutionMonitor monitor_;
  RunResult result_;
};

}  // namespace

RunResult run_lookahead(DomainBinding& binding, TaskPlanner& planner, ObservationSource& camera,
                        SkillExecutor& arm, const RunOptions& options, StepObserver* observer) {
  return Run(binding, planner, camera, arm, options, observer).run();
}

}  // namespace lookahead::executor
