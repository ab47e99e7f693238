// Eager best-first search: A* (f = g + h, ties on lower h, FIFO after that, reopening closed
// nodes when a cheaper path appears), weighted A* (f = g + round(w * h), same ties and
// reopening), and greedy best-first (h only, no reopening, optional preferred-operator
// alternation). Successors are evaluated when generated; the goal test is at expansion,
// which A* needs for optimality.

#include <cmath>

#include "open_list.hpp"
#include "preferred_marks.hpp"
#include "search_context.hpp"

namespace lookahead::planner::detail {

namespace {

constexpr std::int64_t kBoost = 1000;

struct Keys {
  Cost primary;
  Cost secondary;
};

}  // namespace

void eager_search(SearchContext& ctx, SearchResult& result) {
  const SearchAlgorithm algorithm = ctx.options.algorithm;
  const bool greedy = algorithm == SearchAlgorithm::EagerGreedy;
  const bool reopen = !greedy;
  const double weight = algorithm == SearchAlgorithm::WeightedAStar ? ctx.options.weight : 1.0;
  const bool use_preferred = greedy && ctx.wants_preferred();
  auto keys = [&](Cost g, Cost h) -> Keys {
    if (greedy) return {h, 0};
    if (weight == 1.0) return {g + h, h};
    return {g + static_cast<Cost>(std::llround(weight * static_cast<double>(h))), h};
  };

  AlternationOpenList<StateId> open;
  std::vector<std::uint64_t> state(ctx.words + 1), successors;
  std::vector<OperatorId> ops, preferred;
  PreferredMarks preferred_marks(ctx.task.operators.size());

  for (FactId f : ctx.task.initial_state) set_fact(state.data(), f);
  const StateId init = ctx.insert(state.data()).first;
  const Cost h0 = ctx.evaluate(state.data(), nullptr);
  ctx.stats.initial_h = h0 == kDeadEnd ? -1 : h0;
  if (h0 == kDeadEnd) {
    result.status = SearchStatus::Unsolvable;
    return;
  }
  {
    SearchNode& n = ctx.nodes[init];
    n.g = 0;
    n.h = clamp_h(h0);
    n.set_status(NodeStatus::Open);
    const Keys k = keys(0, h0);
    open.regular().push(k.primary, k.secondary, init);
    ctx.report_h(h0);
  }
  Cost best_h = h0;

  while (!open.empty()) {
    if (auto stop = ctx.check_limits(open.memory_bytes())) {
      result.status = *stop;
      return;
    }
    const StateId id = open.pop();
    SearchNode& node = ctx.nodes[id];
    if (node.get_status() == NodeStatus::Closed) continue;
    ctx.registry.unpack(id, state.data());
    if (!greedy) ctx.report_f(Cost{node.g} + node.h);
    if (ctx.goal(state.data())) {
      ctx.extract_plan(id, result);
      return;
    }
    node.set_status(NodeStatus::Closed);
    ++ctx.stats.expanded;

    ops.clear();
    ctx.successors.applicable(state.data(), ops);
    if (use_preferred) {
      // Helpful actions of the expanded state (evaluated again: nodes do not store them).
      preferred.clear();
      ctx.evaluate(state.data(), &preferred);
      preferred_marks.assign(preferred);
    }
    // Build and stage all successors first, so that their hash-table lookups overlap.
    ctx.stage_successors(state, ops, successors);
    const std::size_t stride = ctx.words + 1;
    for (std::size_t i = 0; i < ops.size(); ++i) {
      const OperatorId op = ops[i];
      const std::uint64_t* succ = successors.data() + i * stride;
      ++ctx.stats.generated;
      const StateId sid = ctx.insert_staged(i).first;
      SearchNode& child = ctx.nodes[sid];
      const Cost g = Cost{node.g} + ctx.effects.cost(op);
      const NodeStatus status = child.get_status();
      if (status == NodeStatus::New) {
        // One expansion of a wide task can evaluate thousands of states (childsnack with 20
        // children: 8.7k successors, 0.9 s with FF), so the limits are looked at here too.
        if (auto stop = ctx.check_clock_limits(open.memory_bytes())) {
          result.status = *stop;
          return;
        }
        const Cost h = ctx.evaluate(succ, nullptr);
        if (h == kDeadEnd) {
          child.set_status(NodeStatus::DeadEnd);
          continue;
        }
        child.g = SearchContext::checked_g(g);
        child.h = clamp_h(h);
        child.parent = id;
        child.op = op;
        child.set_status(NodeStatus::Open);
        const Keys k = keys(g, child.h);
        open.regular().push(k.primary, k.secondary, sid);
        if (use_preferred && preferred_marks.contains(op))
          open.preferred().push(k.primary, k.secondary, sid);
        if (h < best_h) {
          // Progress on h: give the preferred list a run of picks.
          best_h = h;
          if (use_preferred) open.boost_preferred(kBoost);
        }
        ctx.report_h(h);
      } else if (status != NodeStatus::DeadEnd && g < child.g) {
        child.g = SearchContext::checked_g(g);
        child.parent = id;
        child.op = op;
        if (!reopen) continue;  // greedy: better parent, same place in the open list
        if (status == NodeStatus::Closed) ++ctx.stats.reopened;
        child.set_status(NodeStatus::Open);
        const Keys k = keys(g, child.h);
        open.regular().push(k.primary, k.secondary, sid);
      }
    }
  }
  result.status = SearchStatus::Unsolvable;
}

}  // namespace lookahead::planner::detail
