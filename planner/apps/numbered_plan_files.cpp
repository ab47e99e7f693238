#include "numbered_plan_files.hpp"

#include <filesystem>
#include <iostream>
#include <system_error>

#include "lookahead/planner/planner.hpp"
#include "lookahead/support/output_file.hpp"

namespace lookahead::planner_cli {

NumberedPlanFiles::NumberedPlanFiles(std::string base) : base_(std::move(base)) {
  for (int n = 1;; ++n) {
    std::error_code error;
    if (!std::filesystem::remove(base_ + "." + std::to_string(n), error)) break;
  }
}

std::string NumberedPlanFiles::write(const std::vector<planner::OperatorId>& plan,
                                     planner::Cost cost) {
  if (!task_) return {};
  planner::Plan rendered;
  rendered.cost = cost;
  rendered.unit_cost = !task_->has_action_costs;
  rendered.steps = planner::plan_steps(*task_, plan);
  const std::string path = base_ + "." + std::to_string(written_ + 1);
  try {
    support::write_output_file(path, planner::to_ipc_plan(rendered));
    ++written_;
    return path;
  } catch (const support::OutputFileError& error) {
    std::cerr << "planner: " << error.what() << '\n';
    failed_ = true;
    return {};
  }
}

}  // namespace lookahead::planner_cli
