#include "evaluator.hpp"

#include <stdexcept>

namespace lookahead::planner::detail {

Evaluator::Evaluator(const GroundTask& task, HeuristicKind kind, bool want_preferred,
                     SearchStatistics& stats)
    : heuristic_(make_heuristic(kind, task)),
      preferred_(want_preferred && heuristic_->provides_preferred()),
      stats_(stats) {}

Cost Evaluator::evaluate(StateId id, StateView state) {
  h_.ensure(std::size_t{id} + 1);
  if (h_[id] != kUnknown) return h_[id];
  ++stats_.evaluated;
  if (!preferred_) return h_[id] = heuristic_->evaluate(state.bits(), nullptr);
  scratch_.clear();
  const Cost h = heuristic_->evaluate(state.bits(), &scratch_);
  if (pool_.size() + scratch_.size() > 0xffffffffu)
    throw std::length_error("search: too many preferred operators stored");
  slices_.ensure(std::size_t{id} + 1);
  slices_[id] = Slice{static_cast<std::uint32_t>(pool_.size()),
                      static_cast<std::uint32_t>(scratch_.size())};
  pool_.insert(pool_.end(), scratch_.begin(), scratch_.end());
  return h_[id] = h;
}

}  // namespace lookahead::planner::detail
