#pragma once
// The heuristic as the search algorithms use it: evaluations are counted in the statistics,
// and each state's h (and, when asked for, its preferred operators) is kept, so a state is
// evaluated at most once per search. Eager greedy search evaluates a state when it generates
// it and reads its preferred operators when it expands it; enforced hill-climbing meets the
// same states in many plateau searches.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "lookahead/planner/search.hpp"
#include "lookahead/planner/search/heuristic.hpp"
#include "lookahead/planner/search/state.hpp"
#include "per_state_data.hpp"

namespace lookahead::planner::detail {

class Evaluator {
 public:
  // want_preferred: compute preferred operators too (when the heuristic has them).
  Evaluator(const GroundTask& task, HeuristicKind kind, bool want_preferred,
            SearchStatistics& stats);

  // h of state `id` (kDeadEnd for a dead end), computed on the first call for the state.
  Cost evaluate(StateId id, StateView state) {
    h_.ensure(std::size_t{id} + 1);
    if (h_[id] != kUnknown) return h_[id];
    ++stats_.evaluated;
    if (!preferred_) return h_[id] = heuristic_->evaluate(state.bits(), nullptr);
    return h_[id] = evaluate_with_preferred(id, state);
  }
  // h of a state evaluated before.
  Cost known_h(StateId id) const { return h_[id]; }
  // The preferred operators found when `id` was evaluated (empty unless uses_preferred()).
  std::span<const OperatorId> preferred(StateId id) const {
    const Slice s = slices_[id];
    return {pool_.data() + s.begin, s.count};
  }
  bool uses_preferred() const { return preferred_; }
  bool admissible() const { return heuristic_->admissible(); }
  std::size_t memory_bytes() const {
    return h_.memory_bytes() + slices_.memory_bytes() + pool_.capacity() * sizeof(OperatorId);
  }

 private:
  static constexpr Cost kUnknown = -1;
  struct Slice {
    std::uint32_t begin = 0;
    std::uint32_t count = 0;
  };

  Cost evaluate_with_preferred(StateId id, StateView state);

  std::unique_ptr<Heuristic> heuristic_;
  bool preferred_;
  SearchStatistics& stats_;
  PerStateData<Cost> h_{kUnknown};
  PerStateData<Slice> slices_;
  std::vector<OperatorId> pool_;  // preferred operators of all evaluated states
  std::vector<OperatorId> scratch_;
};

}  // namespace lookahead::planner::detail
