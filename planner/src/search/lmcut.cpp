#include "lmcut.hpp"

#include <algorithm>
#include <bit>

namespace lookahead::planner::detail {

LmCutHeuristic::LmCutHeuristic(const GroundTask& task, bool incremental)
    : incremental_(incremental),
      relaxed_(task),
      exploration_(relaxed_),
      cost_(relaxed_.num_ops),
      zone_(relaxed_.num_facts, 0),
      op_zone_(relaxed_.num_ops, 0),
      stack_(relaxed_.num_facts) {}

void LmCutHeuristic::mark_goal_zone(std::uint32_t goal_mark) {
  const std::uint32_t* eff_of_begin = relaxed_.eff_of_begin.data();
  const std::uint32_t* eff_of = relaxed_.eff_of.data();
  // Each fact is pushed at most once per walk, so the stack (num_facts long) never overflows.
  std::uint32_t* stack = stack_.data();
  std::size_t top = 0;
  stack[top++] = relaxed_.goal_fact;
  zone_[relaxed_.goal_fact] = goal_mark;
  while (top != 0) {
    const std::uint32_t f = stack[--top];
    for (std::uint32_t k = eff_of_begin[f], ke = eff_of_begin[f + 1]; k < ke; ++k) {
      const std::uint32_t op = eff_of[k];
      // Every achiever of a zone fact is seen here: remember it for the cut test.
      op_zone_[op] = goal_mark;
      if (cost_[op] != 0 || !exploration_.op_fired(op)) continue;
      const std::uint32_t s = exploration_.supporter(op);
      if (zone_[s] == goal_mark) continue;
      zone_[s] = goal_mark;
      stack[top++] = s;
    }
  }
}

void LmCutHeuristic::find_cut(const std::uint64_t* fact_bits, std::uint32_t goal_mark) {
  const std::uint32_t before_mark = goal_mark + 1;
  cut_.clear();
  std::uint32_t* zone = zone_.data();
  std::uint32_t* stack = stack_.data();  // each fact is pushed at most once
  std::size_t top = 0;
  auto reach = [&](std::uint32_t f) {
    if (zone[f] >= goal_mark) return;  // in the goal zone, or already reached this round
    zone[f] = before_mark;
    stack[top++] = f;
  };
  const std::size_t words = (relaxed_.task_facts + 63) / 64;
  for (std::size_t w = 0; w < words; ++w) {
    std::uint64_t word = fact_bits[w];
    while (word) {
      reach(static_cast<std::uint32_t>(w * 64 + std::countr_zero(word)));
      word &= word - 1;
    }
  }
  reach(relaxed_.true_fact);
  const std::uint32_t* eff_begin = relaxed_.eff_begin.data();
  const std::uint32_t* eff = relaxed_.eff.data();
  const std::uint32_t* op_zone = op_zone_.data();
  while (top != 0) {
    const std::uint32_t f = stack[--top];
    for (std::uint32_t op = exploration_.first_supported(f); op != kNone;
         op = exploration_.next_supported(op)) {
      if (op_zone[op] == goal_mark) {
        cut_.push_back(op);
        continue;
      }
      for (std::uint32_t e = eff_begin[op], ee = eff_begin[op + 1]; e < ee; ++e) reach(eff[e]);
    }
  }
}

Cost LmCutHeuristic::evaluate(const std::uint64_t* fact_bits, std::vector<OperatorId>*) {
  std::copy(relaxed_.cost.begin(), relaxed_.cost.end(), cost_.begin());
  exploration_.explore<Combine::Max, true>(fact_bits, cost_.data(), false);
  if (exploration_.fact_cost(relaxed_.goal_fact) >= kInfiniteCost) return kDeadEnd;
  Cost h = 0;
  while (exploration_.fact_cost(relaxed_.goal_fact) != 0) {
    if (epoch_ > 0xfffffff0u) {  // marks about to wrap: start over from clean arrays
      std::fill(zone_.begin(), zone_.end(), 0);
      std::fill(op_zone_.begin(), op_zone_.end(), 0);
      epoch_ = 0;
    }
    const std::uint32_t goal_mark = epoch_ + 1;
    epoch_ += 2;
    mark_goal_zone(goal_mark);
    find_cut(fact_bits, goal_mark);
    Cost cut_cost = kInfiniteCost;
    for (std::uint32_t op : cut_) cut_cost = std::min(cut_cost, cost_[op]);
    // A cut always exists and costs > 0 while the goal costs > 0; guard against loops.
    if (cut_.empty() || cut_cost <= 0 || cut_cost >= kInfiniteCost) break;
    h += cut_cost;
    for (std::uint32_t op : cut_) cost_[op] -= cut_cost;
    if (incremental_)
      exploration_.reduce_max(cut_, cost_.data());
    else
      exploration_.explore<Combine::Max, true>(fact_bits, cost_.data(), false);
  }
  return h;
}

}  // namespace lookahead::planner::detail
