#pragma once
// The search space (Fast Downward's SearchSpace): the state registry and one search node per
// registered state, changed only through the node transitions below, and path tracing from a
// node back to the initial state.
//
//   new --open--> open --close--> closed --reopen--> open     (a cheaper path was found)
//   new --mark_dead_end--> dead end
//
// update_parent() records a cheaper path without moving the node (greedy searches keep its
// place in the open list). On a task with axioms, the registry keeps the basic facts only and
// unpack() evaluates the derived ones again. The space also builds an expansion's successors
// as one batch (stage_successors), so that their hash-table lookups in the registry overlap.

#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "lookahead/planner/search.hpp"
#include "lookahead/planner/search/state.hpp"
#include "lookahead/planner/search/state_registry.hpp"
#include "lookahead/planner/search/successor_generator.hpp"
#include "per_state_data.hpp"

namespace lookahead::planner::detail {

enum class NodeStatus : std::uint32_t { New = 0, Open = 1, Closed = 2, DeadEnd = 3 };

struct SearchNode {
  std::int32_t g = 0;
  std::int32_t h = 0;
  StateId parent = kNoState;
  std::uint32_t op : 30 = kNoOp;
  std::uint32_t status : 2 = 0;

  static constexpr std::uint32_t kNoOp = (1u << 30) - 1;
  NodeStatus get_status() const { return static_cast<NodeStatus>(status); }
  bool is_new() const { return get_status() == NodeStatus::New; }
  bool is_closed() const { return get_status() == NodeStatus::Closed; }
  bool is_dead_end() const { return get_status() == NodeStatus::DeadEnd; }
};
static_assert(sizeof(SearchNode) == 16, "search nodes must stay at 16 bytes");

// Costs are stored in 32 bits; larger values saturate (h) or are reported as an error (g).
inline std::int32_t clamp_h(Cost h) {
  constexpr Cost limit = std::numeric_limits<std::int32_t>::max() - 1;
  return static_cast<std::int32_t>(h > limit ? limit : h);
}
[[noreturn]] void throw_g_overflow();
inline std::int32_t checked_g(Cost g) {
  if (g > std::numeric_limits<std::int32_t>::max() - 1) throw_g_overflow();
  return static_cast<std::int32_t>(g);
}

class SearchSpace {
 public:
  explicit SearchSpace(const GroundTask& task);

  std::size_t size() const { return registry_.size(); }
  std::size_t bytes_per_state() const { return registry_.bytes_per_state(); }
  std::size_t memory_bytes() const { return registry_.memory_bytes() + nodes_.memory_bytes(); }
  // A state buffer of this task's size.
  FactState make_state() const { return FactState(packer_.fact_words()); }

  // Registers a state; returns its id and true when it is new (its node is then New). On a
  // task with axioms only the basic facts are registered (derived ones follow from them).
  std::pair<StateId, bool> insert(StateView state) {
    if (!derived_mask_.empty()) [[unlikely]]
      return insert_bits(basic_facts(state.bits()).bits());
    return insert_bits(state.bits());
  }
  // The state's facts, derived ones evaluated again (they are not stored).
  void unpack(StateId id, FactState& out) const {
    registry_.unpack(id, out.bits());
    if (axioms_) [[unlikely]]
      axioms_->evaluate(out.bits());
  }

  // The successors of `state` by each of `ops`, built and staged as one batch; then
  // staged(i) is the i-th successor and insert_staged(i) registers it (same as insert()).
  void stage_successors(const FactState& state, const std::vector<OperatorId>& ops,
                        const OperatorEffects& effects);
  StateView staged(std::size_t i) const { return StateView(batch_.data() + i * stride_); }
  std::pair<StateId, bool> insert_staged(std::size_t i) {
    auto r = registry_.insert_staged(i);
    if (r.second) nodes_.ensure(registry_.size());
    return r;
  }

  const SearchNode& node(StateId id) const { return nodes_[id]; }

  // Node transitions. open(): a new node reached from `parent` by `op` with path cost g.
  void open_initial(StateId id, Cost h);
  void open(StateId id, StateId parent, OperatorId op, Cost g, Cost h) {
    set_parent(id, parent, op, g);
    nodes_[id].h = clamp_h(h);
    set_status(id, NodeStatus::Open);
  }
  void reopen(StateId id, StateId parent, OperatorId op, Cost g) {
    set_parent(id, parent, op, g);
    set_status(id, NodeStatus::Open);
  }
  void update_parent(StateId id, StateId parent, OperatorId op, Cost g) {
    set_parent(id, parent, op, g);
  }
  void close(StateId id) { set_status(id, NodeStatus::Closed); }
  void mark_dead_end(StateId id) { set_status(id, NodeStatus::DeadEnd); }
  // Back to open without a new parent (enforced hill-climbing takes nodes off its path).
  void unclose(StateId id) { set_status(id, NodeStatus::Open); }

  // The operators from the initial state to `goal` by parent pointers, and their cost.
  void trace_path(StateId goal, const GroundTask& task, SearchResult& result) const;

 private:
  void set_status(StateId id, NodeStatus s) {
    nodes_[id].status = static_cast<std::uint32_t>(s);
  }
  void set_parent(StateId id, StateId parent, OperatorId op, Cost g) {
    SearchNode& n = nodes_[id];
    n.g = checked_g(g);
    n.parent = parent;
    n.op = op;
  }

  std::pair<StateId, bool> insert_bits(const std::uint64_t* bits);
  // Axiom tasks: a copy of `bits` without the derived facts, in basic_.
  StateView basic_facts(const std::uint64_t* bits);
  // Builds the batch; `registry_key(bits)` gives the words the registry stages for a successor.
  template <class RegistryKey>
  void stage_batch(const FactState& state, const std::vector<OperatorId>& ops,
                   const OperatorEffects& effects, RegistryKey registry_key);

  std::vector<std::uint64_t> derived_mask_;       // per word; empty without axioms
  std::vector<std::uint64_t> basic_;              // scratch of basic_facts
  std::unique_ptr<const AxiomEvaluator> axioms_;  // null without axioms
  StatePacker packer_;
  StateRegistry registry_;
  PerStateData<SearchNode> nodes_;
  std::size_t stride_;                 // words per successor in the batch
  std::vector<std::uint64_t> batch_;  // stage_successors' states, stride_ words apiece
};

}  // namespace lookahead::planner::detail
