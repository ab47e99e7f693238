#include "lookahead/planner/ground_task.hpp"

#include <algorithm>

namespace lookahead::planner {

bool GroundTask::has_conditional_effects() const {
  return std::any_of(operators.begin(), operators.end(),
                     [](const GroundOperator& op) { return !op.conditional_effects.empty(); });
}

}  // namespace lookahead::planner
