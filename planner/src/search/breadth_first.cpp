// Breadth-first search with duplicate detection and the goal test at generation. States get
// ids in the order they are first generated, which is breadth-first order, so the FIFO
// queue is simply the id range [next, registry.size()): no separate open list.

#include "search_context.hpp"

namespace lookahead::planner::detail {

void breadth_first_search(SearchContext& ctx, SearchResult& result) {
  std::vector<std::uint64_t> state(ctx.words + 1), successors;
  std::vector<OperatorId> ops;
  for (FactId f : ctx.task.initial_state) set_fact(state.data(), f);
  const StateId init = ctx.insert(state.data()).first;
  ctx.nodes[init].set_status(NodeStatus::Open);
  if (ctx.goal(state.data())) {
    ctx.extract_plan(init, result);
    return;
  }
  for (StateId next = 0; next < ctx.registry.size(); ++next) {
    if (auto stop = ctx.check_limits(0)) {
      result.status = *stop;
      return;
    }
    ctx.registry.unpack(next, state.data());
    ++ctx.stats.expanded;
    SearchNode& node = ctx.nodes[next];
    node.set_status(NodeStatus::Closed);
    ops.clear();
    ctx.successors.applicable(state.data(), ops);
    // Build and stage all successors first, so that their hash-table lookups overlap.
    ctx.stage_successors(state, ops, successors);
    const std::size_t stride = ctx.words + 1;
    for (std::size_t i = 0; i < ops.size(); ++i) {
      const OperatorId op = ops[i];
      const std::uint64_t* succ = successors.data() + i * stride;
      ++ctx.stats.generated;
      const auto [id, is_new] = ctx.insert_staged(i);
      if (!is_new) continue;
      SearchNode& child = ctx.nodes[id];
      child.parent = next;
      child.op = op;
      child.g = SearchContext::checked_g(Cost{node.g} + ctx.effects.cost(op));
      child.set_status(NodeStatus::Open);
      if (ctx.goal(succ)) {
        ctx.extract_plan(id, result);
        return;
      }
    }
  }
  result.status = SearchStatus::Unsolvable;
}

}  // namespace lookahead::planner::detail
