#include "duplicate_operators.hpp"

#include <string>
#include <unordered_set>

namespace lookahead::planner::grounding {

bool may_have_duplicate_operators(const LiftedTask& task) {
  std::unordered_set<std::string> names;
  for (const auto& schema : task.schemas) {
    if (schema.parameters.size() > schema.arity || !names.insert(schema.name).second) return true;
  }
  return false;
}

namespace {

void append(std::string& key, const FactList& facts) {
  key += std::to_string(facts.size());
  for (FactId f : facts) {
    key += ',';
    key += std::to_string(f);
  }
  key += ';';
}

// Everything that makes an operator what it is, as text.
std::string identity(const GroundOperator& op) {
  std::string key = op.name + '|' + std::to_string(op.cost) + '|';
  for (const FactList* list : {&op.preconditions, &op.negative_preconditions, &op.add_effects,
                               &op.delete_effects}) {
    append(key, *list);
  }
  for (const auto& effect : op.conditional_effects) {
    key += '|';
    for (const FactList* list : {&effect.conditions, &effect.negative_conditions,
                                 &effect.add_effects, &effect.delete_effects}) {
      append(key, *list);
    }
  }
  return key;
}

}  // namespace

void remove_duplicate_operators(GroundTask& task) {
  std::unordered_set<std::string> seen;
  std::size_t kept = 0;
  for (auto& op : task.operators) {
    if (!seen.insert(identity(op)).second) continue;
    if (&op != &task.operators[kept]) task.operators[kept] = std::move(op);
    ++kept;
  }
  task.operators.erase(task.operators.begin() + static_cast<std::ptrdiff_t>(kept),
                       task.operators.end());
}

}  // namespace lookahead::planner::grounding
