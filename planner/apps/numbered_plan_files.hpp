#pragma once
// Fast Downward's plan files for anytime search: every better plan goes to PLAN-FILE.1,
// PLAN-FILE.2, ... as soon as it is found, so a run stopped by its time limit keeps them.

#include <memory>
#include <string>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner_cli {

class NumberedPlanFiles {
 public:
  // Removes PLAN-FILE.1, .2, ... left by an earlier run, so that the numbers seen afterwards
  // are this run's only.
  explicit NumberedPlanFiles(std::string base);

  // The task whose operator ids the plans name (set when grounding ends).
  void set_task(std::shared_ptr<const planner::GroundTask> task) { task_ = std::move(task); }
  // Writes the next file and returns its path; a failure is reported on stderr and remembered
  // (and the path is empty).
  std::string write(const std::vector<planner::OperatorId>& plan, planner::Cost cost);

  int written() const { return written_; }
  bool failed() const { return failed_; }

 private:
  std::string base_;
  std::shared_ptr<const planner::GroundTask> task_;
  int written_ = 0;
  bool failed_ = false;
};

}  // namespace lookahead::planner_cli
