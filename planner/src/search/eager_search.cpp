// Eager best-first search: successors are evaluated when generated, the goal test is at
// expansion (which A* needs for optimality). The ordering policy makes it A* (f = g + h),
// weighted A* (f = g + round(w * h)), both reopening closed nodes when a cheaper path
// appears, or greedy best-first search (h only, no reopening, with the optional alternation
// with a preferred-operator list, boosted on every new best h).

#include "open_list.hpp"
#include "orderings.hpp"
#include "preferred_marks.hpp"
#include "search_engine.hpp"

namespace lookahead::planner::detail {

namespace {

template <class Ordering>
class EagerSearch final : public SearchEngine {
 public:
  EagerSearch(SearchContext& ctx, Ordering ordering, bool use_preferred)
      : SearchEngine(ctx),
        evaluator_(ctx.task, ctx.options.heuristic, use_preferred, ctx.stats),
        open_(ordering),
        state_(ctx.space.make_state()),
        preferred_marks_(ctx.task.operators.size()) {}

  std::optional<SearchStatus> initialize() override {
    const auto start = ctx_.start(state_, &evaluator_);
    if (!start) return SearchStatus::Unsolvable;
    ctx_.space.open_initial(start->id, start->h);
    open_.push(0, start->h, false, start->id);
    best_h_ = start->h;
    return std::nullopt;
  }

  std::optional<SearchStatus> step() override {
    const StateId id = open_.pop();
    if (!ctx_.space.node(id).is_closed()) {
      if (auto decided = expand(id)) return decided;
    }
    if (open_.empty()) return SearchStatus::Unsolvable;
    return std::nullopt;
  }

  std::size_t memory_bytes() const override {
    return open_.memory_bytes() + evaluator_.memory_bytes();
  }

 private:
  // Expands `id` unless it is a goal (Solved); a status when a limit is hit meanwhile.
  std::optional<SearchStatus> expand(StateId id) {
    SearchSpace& space = ctx_.space;
    space.unpack(id, state_);
    const SearchNode& node = space.node(id);
    if constexpr (Ordering::kReportsF) ctx_.report_f(Cost{node.g} + node.h);
    if (ctx_.goal(state_)) return ctx_.solved(id);
    space.close(id);
    ++ctx_.stats.expanded;
    ops_.clear();
    ctx_.successors.applicable(state_.bits(), ops_);
    if (evaluator_.uses_preferred()) preferred_marks_.assign(evaluator_.preferred(id));
    space.stage_successors(state_, ops_, ctx_.effects);
    const Cost parent_g = node.g;
    for (std::size_t i = 0; i < ops_.size(); ++i) {
      ++ctx_.stats.generated;
      const Cost g = parent_g + ctx_.effects.cost(ops_[i]);
      if (ctx_.options.cost_bound && g >= *ctx_.options.cost_bound) continue;
      const StateId child = space.insert_staged(i).first;
      const SearchNode& c = space.node(child);
      if (c.is_new()) {
        if (auto stop = ctx_.check_clock_limits(memory_bytes())) return stop;
        generate(id, ops_[i], child, g, space.staged(i));
      } else if (!c.is_dead_end() && g < c.g) {
        improve_path(id, ops_[i], child, g);
      }
    }
    return std::nullopt;
  }

  // A new successor: evaluated, then opened or marked a dead end.
  void generate(StateId parent, OperatorId op, StateId child, Cost g, StateView state) {
    const Cost h = evaluator_.evaluate(child, state);
    if (h == kDeadEnd) {
      ctx_.space.mark_dead_end(child);
      return;
    }
    ctx_.space.open(child, parent, op, g, h);
    const bool preferred = evaluator_.uses_preferred() && preferred_marks_.contains(op);
    open_.push(g, ctx_.space.node(child).h, preferred, child);
    if (h < best_h_) {
      best_h_ = h;
      if (evaluator_.uses_preferred()) open_.boost_preferred(kPreferredBoost);
    }
    ctx_.report_h(h);
  }

  // A cheaper path to a known node: reopened (A*, weighted A*) or only re-parented (greedy).
  void improve_path(StateId parent, OperatorId op, StateId child, Cost g) {
    SearchSpace& space = ctx_.space;
    if constexpr (!Ordering::kReopen) {
      space.update_parent(child, parent, op, g);
    } else {
      if (space.node(child).is_closed()) ++ctx_.stats.reopened;
      space.reopen(child, parent, op, g);
      open_.push(g, space.node(child).h, false, child);
    }
  }

  Evaluator evaluator_;
  OrderedAlternationList<StateId, Ordering> open_;
  FactState state_;
  std::vector<OperatorId> ops_;
  PreferredMarks preferred_marks_;
  Cost best_h_ = kDeadEnd;
};

}  // namespace

std::unique_ptr<SearchEngine> make_eager_search(SearchContext& ctx) {
  const SearchOptions& o = ctx.options;
  switch (o.algorithm) {
    case SearchAlgorithm::EagerGreedy:
      return std::make_unique<EagerSearch<GreedyOrdering>>(ctx, GreedyOrdering{},
                                                           o.preferred_operators);
    case SearchAlgorithm::WeightedAStar:
      if (o.weight != 1.0)
        return std::make_unique<EagerSearch<WeightedAStarOrdering>>(
            ctx, WeightedAStarOrdering{o.weight}, false);
      [[fallthrough]];
    default:
      return std::make_unique<EagerSearch<AStarOrdering>>(ctx, AStarOrdering{}, false);
  }
}

}  // namespace lookahead::planner::detail
