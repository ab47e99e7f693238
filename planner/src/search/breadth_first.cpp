// Breadth-first search with duplicate detection and the goal test at generation. States get
// ids in the order they are first generated, which is breadth-first order, so the FIFO
// queue is simply the id range [next, registered states): no separate open list.

#include "search_engine.hpp"

namespace lookahead::planner::detail {

namespace {

class BreadthFirstSearch final : public SearchEngine {
 public:
  explicit BreadthFirstSearch(SearchContext& ctx)
      : SearchEngine(ctx), state_(ctx.space.make_state()) {}

  std::optional<SearchStatus> initialize() override {
    const StateId init = ctx_.start(state_, nullptr)->id;
    ctx_.space.open_initial(init, 0);
    if (ctx_.goal(state_.bits())) return ctx_.solved(init);
    return std::nullopt;
  }

  std::optional<SearchStatus> step() override {
    if (auto solved = expand(next_)) return solved;
    if (++next_ == ctx_.space.size()) return SearchStatus::Unsolvable;
    return std::nullopt;
  }

  std::size_t memory_bytes() const override { return 0; }

 private:
  // Generates the successors of `id`; Solved when one is a goal.
  std::optional<SearchStatus> expand(StateId id) {
    SearchSpace& space = ctx_.space;
    space.unpack(id, state_);
    ++ctx_.stats.expanded;
    space.close(id);
    ops_.clear();
    ctx_.successors.applicable(state_.bits(), ops_);
    space.stage_successors(state_, ops_, ctx_.effects);
    const Cost g = space.node(id).g;
    for (std::size_t i = 0; i < ops_.size(); ++i) {
      ++ctx_.stats.generated;
      const auto [child, is_new] = space.insert_staged(i);
      if (!is_new) continue;
      space.open(child, id, ops_[i], g + ctx_.effects.cost(ops_[i]), 0);
      if (ctx_.goal(space.staged(i).bits())) return ctx_.solved(child);
    }
    return std::nullopt;
  }

  FactState state_;
  std::vector<OperatorId> ops_;
  StateId next_ = 0;
};

}  // namespace

std::unique_ptr<SearchEngine> make_breadth_first_search(SearchContext& ctx) {
  return std::make_unique<BreadthFirstSearch>(ctx);
}

}  // namespace lookahead::planner::detail
