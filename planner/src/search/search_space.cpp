#include "search_space.hpp"

#include <algorithm>
#include <stdexcept>

namespace lookahead::planner::detail {

void throw_g_overflow() {
  throw std::overflow_error("search: path cost exceeds the 32-bit g range");
}

SearchSpace::SearchSpace(const GroundTask& task)
    : packer_(task), registry_(packer_), stride_(std::max<std::size_t>(packer_.fact_words(), 1)) {
  if (!task.has_axioms()) return;
  derived_mask_.assign(stride_, 0);
  for (FactId f : task.derived_facts) set_fact(derived_mask_.data(), f);
  basic_.resize(stride_);
  axioms_ = std::make_unique<const AxiomEvaluator>(task);
}

std::pair<StateId, bool> SearchSpace::insert_bits(const std::uint64_t* bits) {
  auto r = registry_.insert(bits);
  if (r.second) nodes_.ensure(registry_.size());
  return r;
}

StateView SearchSpace::basic_facts(const std::uint64_t* bits) {
  for (std::size_t w = 0; w < stride_; ++w) basic_[w] = bits[w] & ~derived_mask_[w];
  return StateView(basic_.data());
}

template <class RegistryKey>
void SearchSpace::stage_batch(const FactState& state, const std::vector<OperatorId>& ops,
                              const OperatorEffects& effects, RegistryKey registry_key) {
  batch_.resize(ops.size() * stride_);
  registry_.clear_staged();
  for (std::size_t i = 0; i < ops.size(); ++i) {
    std::uint64_t* bits = batch_.data() + i * stride_;
    std::copy_n(state.bits(), stride_, bits);
    effects.apply(ops[i], bits);
    registry_.stage(registry_key(bits));
  }
}

// With axioms the successors keep their derived facts (heuristics and the goal test read
// them) and the registry is given their basic facts.
void SearchSpace::stage_successors(const FactState& state, const std::vector<OperatorId>& ops,
                                   const OperatorEffects& effects) {
  if (axioms_) [[unlikely]] {
    stage_batch(state, ops, effects,
                [this](const std::uint64_t* bits) { return basic_facts(bits).bits(); });
  } else {
    stage_batch(state, ops, effects, [](const std::uint64_t* bits) { return bits; });
  }
}

void SearchSpace::open_initial(StateId id, Cost h) {
  SearchNode& n = nodes_[id];
  n.g = 0;
  n.h = clamp_h(h);
  set_status(id, NodeStatus::Open);
}

void SearchSpace::trace_path(StateId goal, const GroundTask& task, SearchResult& result) const {
  result.plan.clear();
  result.cost = 0;
  for (StateId s = goal; nodes_[s].parent != kNoState; s = nodes_[s].parent) {
    result.plan.push_back(nodes_[s].op);
    result.cost += task.operators[nodes_[s].op].cost;
  }
  std::reverse(result.plan.begin(), result.plan.end());
  result.status = SearchStatus::Solved;
}

}  // namespace lookahead::planner::detail
