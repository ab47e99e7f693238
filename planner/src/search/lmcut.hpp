#pragma once
// LM-cut (Helmert & Domshlak 2009), admissible. Repeats: compute hmax with the current
// (reduced) operator costs; if the goal costs 0, stop. Otherwise the goal zone is the set of
// facts from which the goal is reached through zero-cost operators along hmax supporters;
// the cut is every operator whose supporter is reachable from the state without entering
// the goal zone and that has an effect in it. The cut is a disjunctive action landmark: add
// its minimum cost to h and subtract it from every cut operator's cost. A goal unreachable
// in the first relaxation is a dead end.

#include "lookahead/planner/search/heuristic.hpp"
#include "relaxed_exploration.hpp"

namespace lookahead::planner::detail {

class LmCutHeuristic final : public Heuristic {
 public:
  // incremental: after each cut, propagate the cost decrease through hmax instead of
  // recomputing it. Both use the same canonical supporter rule (see relaxed_exploration.hpp),
  // so they find the same cuts and give the same value; the full recomputation is kept for
  // checks.
  explicit LmCutHeuristic(const GroundTask& task, bool incremental = true);
  Cost evaluate(const std::uint64_t* fact_bits, std::vector<OperatorId>* preferred) override;
  bool admissible() const override { return true; }

 private:
  void mark_goal_zone(std::uint32_t goal_mark);
  void find_cut(const std::uint64_t* fact_bits, std::uint32_t goal_mark);

  bool incremental_;
  RelaxedTask relaxed_;
  RelaxedExploration exploration_;
  std::vector<Cost> cost_;  // reduced operator costs
  // Round marks instead of per-round resets: in round r (goal_mark = 2r + 1), a fact is in
  // the goal zone iff zone_[f] == goal_mark and reached before it iff == goal_mark + 1; an
  // operator has an effect in the goal zone iff op_zone_[op] == goal_mark.
  std::vector<std::uint32_t> zone_;
  std::vector<std::uint32_t> op_zone_;
  std::uint32_t epoch_ = 0;
  std::vector<std::uint32_t> stack_;  // num_facts entries: the walks' explicit stack
  std::vector<std::uint32_t> cut_;
};

}  // namespace lookahead::planner::detail
