// Lazy greedy best-first search (Fast Downward's lazy_greedy with preferred operators).
// The open lists hold (parent, operator) pairs with the parent's h as key; a successor is
// generated and evaluated only when its pair is popped, so most generated states are never
// built. With a heuristic that provides preferred operators, pairs whose operator is
// preferred in the parent also go into a preferred list; the two lists alternate, and each
// new best h boosts the preferred list by 1000 picks. No reopening; the goal test is at
// expansion. Exhausting the open lists proves the task unsolvable (every reachable state
// was expanded or is a dead end).
//
// With type-based exploration (SearchOptions::type_exploration), every pair also goes into a
// TypeBasedOpenList keyed by (parent's h, successor's g), taking turns with the other lists:
// the lists are picked by the lowest priority counter (regular, preferred, type-based on
// ties), each pick raising the counter by one, and a boost lowers only the preferred list's.

#include <algorithm>

#include "open_list.hpp"
#include "preferred_marks.hpp"
#include "search_context.hpp"
#include "type_based_open_list.hpp"

namespace lookahead::planner::detail {

namespace {
constexpr std::int64_t kBoost = 1000;
struct Pending {
  StateId parent;
  OperatorId op;
};

// The regular and preferred lists and, optionally, the type-based one (never picked when
// empty, so without type-based exploration this is the two-list alternation).
class LazyOpenLists {
 public:
  LazyOpenLists(bool types, std::uint32_t seed) : use_types_(types), types_(seed) {}
  void push(Cost key, Cost g, bool preferred, const Pending& p) {
    lists_[0].push(key, 0, p);
    if (preferred) lists_[1].push(key, 0, p);
    if (use_types_) types_.push(key, g, p);
  }
  bool empty() const { return lists_[0].empty() && lists_[1].empty() && types_.empty(); }
  void boost_preferred(std::int64_t amount) { rule_.boost(1, amount); }
  Pending pop() {
    const std::size_t pick = rule_.pick([this](std::size_t i) { return !list_empty(i); });
    return pick == 2 ? types_.pop() : lists_[pick].pop();
  }
  std::size_t memory_bytes() const {
    return lists_[0].memory_bytes() + lists_[1].memory_bytes() + types_.memory_bytes();
  }

 private:
  bool list_empty(std::size_t i) const { return i == 2 ? types_.empty() : lists_[i].empty(); }

  bool use_types_;
  BucketOpenList<Pending> lists_[2];
  TypeBasedOpenList<Pending> types_;
  AlternationRule<3> rule_;
};
}  // namespace

void lazy_greedy_search(SearchContext& ctx, SearchResult& result) {
  const bool use_preferred = ctx.wants_preferred();
  LazyOpenLists open(ctx.options.type_exploration, ctx.options.random_seed);
  std::vector<std::uint64_t> state(ctx.words + 1), succ(ctx.words + 1);
  std::vector<OperatorId> ops, preferred;
  PreferredMarks preferred_marks(ctx.task.operators.size());

  for (FactId f : ctx.task.initial_state) set_fact(state.data(), f);
  StateId current = ctx.insert(state.data()).first;
  const Cost h0 = ctx.evaluate(state.data(), use_preferred ? &preferred : nullptr);
  ctx.stats.initial_h = h0 == kDeadEnd ? -1 : h0;
  if (h0 == kDeadEnd) {
    result.status = SearchStatus::Unsolvable;
    return;
  }
  ctx.nodes[current].g = 0;
  ctx.nodes[current].h = clamp_h(h0);
  ctx.report_h(h0);
  Cost best_h = h0;

  while (true) {
    if (auto stop = ctx.check_limits(open.memory_bytes())) {
      result.status = *stop;
      return;
    }
    // Expand `current`: its state is in `state`, its preferred operators in `preferred`.
    SearchNode& node = ctx.nodes[current];
    if (ctx.goal(state.data())) {
      ctx.extract_plan(current, result);
      return;
    }
    node.set_status(NodeStatus::Closed);
    ++ctx.stats.expanded;
    ops.clear();
    ctx.successors.applicable(state.data(), ops);
    if (use_preferred) {
      preferred_marks.assign(preferred);
    }
    const Cost key = node.h;
    for (OperatorId op : ops)
      open.push(key, Cost{node.g} + ctx.effects.cost(op),
                use_preferred && preferred_marks.contains(op), Pending{current, op});

    // Fetch the next state to expand.
    bool found = false;
    while (!open.empty()) {
      const Pending p = open.pop();
      ctx.registry.unpack(p.parent, succ.data());
      ctx.effects.apply(p.op, succ.data());
      ++ctx.stats.generated;
      const StateId sid = ctx.insert(succ.data()).first;
      SearchNode& child = ctx.nodes[sid];
      if (child.get_status() != NodeStatus::New) continue;
      const SearchNode& parent = ctx.nodes[p.parent];
      preferred.clear();
      const Cost h = ctx.evaluate(succ.data(), use_preferred ? &preferred : nullptr);
      if (h == kDeadEnd) {
        child.set_status(NodeStatus::DeadEnd);
        continue;
      }
      child.g = SearchContext::checked_g(Cost{parent.g} + ctx.effects.cost(p.op));
      child.h = clamp_h(h);
      child.parent = p.parent;
      child.op = p.op;
      child.set_status(NodeStatus::Open);
      if (h < best_h) {
        best_h = h;
        if (use_preferred) open.boost_preferred(kBoost);
      }
      ctx.report_h(h);
      current = sid;
      std::swap(state, succ);
      found = true;
      break;
    }
    if (!found) {
      result.status = SearchStatus::Unsolvable;
      return;
    }
  }
}

}  // namespace lookahead::planner::detail
