#include "lookahead/planner/ground_task.hpp"

#include <algorithm>

namespace lookahead::planner {

bool GroundTask::has_conditional_effects() const {
  return std::any_of(operators.begin(), operators.end(),
                     [](const GroundOperator& op) { return !op.conditional_effects.empty(); });
}

bool GroundTask::is_negated_fact(FactId f) const {
  return std::binary_search(negated_facts.begin(), negated_facts.end(), f);
}

}  // namespace lookahead::planner
