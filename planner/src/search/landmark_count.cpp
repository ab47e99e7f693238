#include "landmark_count.hpp"

#include <algorithm>

namespace lookahead::planner::detail {

namespace {

// The cheapest of `ops` plus `offset`; `fallback` when there is none.
Cost cheapest(const GroundTask& task, const std::vector<OperatorId>& ops, Cost offset,
              Cost fallback) {
  if (ops.empty()) return fallback;
  Cost best = task.operators[ops.front()].cost;
  for (OperatorId o : ops) best = std::min(best, task.operators[o].cost);
  return best + offset;
}

}  // namespace

LandmarkCount::LandmarkCount(const GroundTask& task, const LandmarkGraph& graph,
                             LandmarkWeights weights)
    : graph_(graph),
      words_(std::max<std::size_t>((graph.size() + 63) / 64, 1)),
      achieves_(task.operators.size()),
      first_cost_(graph.size(), 1),
      again_cost_(graph.size(), 1) {
  const auto& lms = graph.landmarks();
  for (std::uint32_t i = 0; i < lms.size(); ++i) {
    for (OperatorId o : lms[i].achievers) achieves_[o].push_back(i);
    if (!weights.by_cost) continue;
    again_cost_[i] = cheapest(task, lms[i].achievers, weights.offset, weights.offset);
    first_cost_[i] = cheapest(task, lms[i].first_achievers, weights.offset, again_cost_[i]);
  }
}

bool LandmarkCount::holds(std::uint32_t lm, StateView state) const {
  for (FactId f : graph_.landmarks()[lm].facts)
    if (state.test(f)) return true;
  return false;
}

bool LandmarkCount::parents_accepted(const std::uint64_t* accepted, std::uint32_t lm) const {
  const Landmark& l = graph_.landmarks()[lm];
  for (std::uint32_t p : l.parents)
    if (!is_accepted(accepted, p)) return false;
  for (std::uint32_t p : l.reasonable_parents)
    if (!is_accepted(accepted, p)) return false;
  for (std::uint32_t p : l.natural_parents)
    if (!is_accepted(accepted, p)) return false;
  return true;
}

void LandmarkCount::initial_accepted(StateView state, std::uint64_t* accepted) const {
  std::fill_n(accepted, words_, 0);
  for (std::uint32_t i = 0; i < graph_.size(); ++i)
    if (holds(i, state)) accepted[i >> 6] |= std::uint64_t{1} << (i & 63);
}

void LandmarkCount::child_accepted(const std::uint64_t* parent, StateView child,
                                   std::uint64_t* out) const {
  std::copy_n(parent, words_, out);
  for (std::uint32_t i = 0; i < graph_.size(); ++i)
    if (!is_accepted(parent, i) && holds(i, child) && parents_accepted(parent, i))
      out[i >> 6] |= std::uint64_t{1} << (i & 63);
}

bool LandmarkCount::required_again(const std::uint64_t* accepted, std::uint32_t lm,
                                   StateView state) const {
  const Landmark& l = graph_.landmarks()[lm];
  if (!is_accepted(accepted, lm) || holds(lm, state)) return false;
  if (l.goal) return true;
  for (std::uint32_t c : l.children)
    if (!is_accepted(accepted, c)) return true;
  return false;
}

Cost LandmarkCount::value(const std::uint64_t* accepted, StateView state) const {
  Cost h = 0;
  for (std::uint32_t i = 0; i < graph_.size(); ++i) {
    const bool first = !is_accepted(accepted, i);
    if (!first && !required_again(accepted, i, state)) continue;
    const Landmark& lm = graph_.landmarks()[i];
    if (lm.achievers.empty() && !lm.derived && !holds(i, state)) return kDeadEnd;
    h += first ? first_cost_[i] : again_cost_[i];
  }
  return h;
}

void LandmarkCount::preferred(const std::uint64_t* accepted, StateView state,
                              const std::vector<OperatorId>& applicable,
                              std::vector<OperatorId>& out) const {
  for (OperatorId o : applicable) {
    for (std::uint32_t lm : achieves_[o]) {
      const bool next = !is_accepted(accepted, lm) && !holds(lm, state) &&
                        parents_accepted(accepted, lm);
      if (next || required_again(accepted, lm, state)) {
        out.push_back(o);
        break;
      }
    }
  }
}

}  // namespace lookahead::planner::detail
