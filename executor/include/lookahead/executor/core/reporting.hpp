#pragma once
// Output of a run: the step log for people, the JSON-lines trace for tools, and the final
// table in the form of the thesis' Table 5.3.
//
// Trace: one JSON object per line and per step, with keys "step", "observation" (objects with
// class, confidence, position), "estimated" (atoms), "expected" (atoms, null before the first
// action), "difference" ({"missing", "unexpected"}), "goal", "goal_changed", "replanned",
// "replan_reason", "planning" (status, reason, seconds, ground/search seconds, operators,
// expanded), "plan" (remaining actions), "action", "skill" (object, from, to), "outcome"
// (status, message), "changes" (appeared, disappeared, moved, excluded) and "time" (detection,
// localisation, estimation, planning, motion; seconds). A last line with "result" closes it.
//
// Exceptions: none but std::bad_alloc (trace and log writes go to the given stream).

#include <ostream>
#include <string>
#include <vector>

#include "lookahead/executor/core/run_lookahead.hpp"

namespace lookahead::executor {

class TraceWriter : public StepObserver {
 public:
  explicit TraceWriter(std::ostream& out) : out_(out) {}
  void on_step(const StepRecord& record) override;
  void write_result(const RunResult& result);

 private:
  std::ostream& out_;
};

class StepLog : public StepObserver {
 public:
  explicit StepLog(std::ostream& out) : out_(out) {}
  void on_step(const StepRecord& record) override;

 private:
  std::ostream& out_;
};

// Forwards every step to several observers.
class StepObservers : public StepObserver {
 public:
  void add(StepObserver* observer) { observers_.push_back(observer); }
  void on_step(const StepRecord& record) override {
    for (auto* observer : observers_) observer->on_step(record);
  }

 private:
  std::vector<StepObserver*> observers_;
};

// Mean and total seconds per phase over the steps of a run.
struct PhaseSummary {
  PhaseTimes mean;
  PhaseTimes total;
  int steps = 0;
};
PhaseSummary summarise(const RunResult& result);

// The Table 5.3-style table: object detection, 3D localisation, state check and replan (state
// estimation + planning), total per step, next to the thesis' numbers; motion on its own line.
std::string final_table(const RunResult& result, const std::string& title);

}  // namespace lookahead::executor
