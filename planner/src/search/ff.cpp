#include "ff.hpp"

#include <algorithm>

#include "lookahead/planner/search/state_registry.hpp"

namespace lookahead::planner::detail {

FFHeuristic::FFHeuristic(const GroundTask& task)
    : relaxed_(task, /*merge_equal_preconditions=*/true),
      exploration_(relaxed_),
      op_mark_(relaxed_.num_task_ops, 0),
      fact_mark_(relaxed_.num_facts, 0) {}

Cost FFHeuristic::evaluate(const std::uint64_t* fact_bits, std::vector<OperatorId>* preferred) {
  exploration_.explore<Combine::Add>(fact_bits, relaxed_.cost.data(), true);
  if (!exploration_.op_fired(relaxed_.goal_op)) return kDeadEnd;
  if (++epoch_ == 0) {
    std::fill(op_mark_.begin(), op_mark_.end(), 0);
    std::fill(fact_mark_.begin(), fact_mark_.end(), 0);
    epoch_ = 1;
  }
  // Walk best supporters back from the goal operator's preconditions.
  stack_.clear();
  plan_.clear();
  const auto& pre_begin = relaxed_.pre_begin;
  const auto& pre = relaxed_.pre;
  for (std::uint32_t k = pre_begin[relaxed_.goal_op]; k < pre_begin[relaxed_.goal_op + 1]; ++k)
    stack_.push_back(pre[k]);
  Cost h = 0;
  while (!stack_.empty()) {
    const std::uint32_t f = stack_.back();
    stack_.pop_back();
    if (fact_mark_[f] == epoch_) continue;
    fact_mark_[f] = epoch_;
    const std::uint32_t op = exploration_.reached_by(f);  // a task operator
    if (op == kNone || op_mark_[op] == epoch_) continue;  // true in the state, or planned
    op_mark_[op] = epoch_;
    plan_.push_back(op);
    const std::uint32_t r = relaxed_.relaxed_of[op];
    h += relaxed_.cost[r];
    for (std::uint32_t k = pre_begin[r]; k < pre_begin[r + 1]; ++k)
      if (fact_mark_[pre[k]] != epoch_) stack_.push_back(pre[k]);
  }
  if (preferred) {
    for (std::uint32_t op : plan_) {
      // Applicable: every positive precondition has relaxed cost 0 (true now, or the
      // artificial true fact) and no negative precondition holds.
      bool applicable = true;
      const std::uint32_t r = relaxed_.relaxed_of[op];
      for (std::uint32_t k = pre_begin[r]; k < pre_begin[r + 1] && applicable; ++k)
        applicable =
            exploration_.reached_by(pre[k]) == kNone && exploration_.fact_cost(pre[k]) == 0;
      for (std::uint32_t k = relaxed_.neg_begin[op]; k < relaxed_.neg_begin[op + 1] && applicable;
           ++k)
        applicable = !test_fact(fact_bits, relaxed_.neg[k]);
      if (applicable) preferred->push_back(op);
    }
  }
  return h;
}

}  // namespace lookahead::planner::detail
