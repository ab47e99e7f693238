// Lazy greedy best-first search (Fast Downward's lazy_greedy with preferred operators).
// The open lists hold (parent, operator) pairs with the parent's h as key, stored as one run
// per expansion (successor_runs.hpp); a successor is generated and evaluated only when its
// pair is popped, so most generated states are never built. With a heuristic that provides
// preferred operators, pairs whose operator is preferred in the parent also go into a preferred
// list; the two lists alternate, and each new best h boosts the preferred list by 1000 picks. No
// reopening; the goal test is at expansion. Exhausting the open lists proves the task unsolvable
// (every reachable state was expanded or is a dead end).
//
// With type-based exploration (SearchOptions::type_exploration), every pair also goes into a
// TypeBasedOpenList keyed by (parent's h, successor's g), taking turns with the other lists:
// the lists are picked by the lowest priority counter (regular, preferred, type-based on
// ties), each pick raising the counter by one, and a boost lowers only the preferred list's.

#include "open_list.hpp"
#include "orderings.hpp"
#include "preferred_marks.hpp"
#include "search_engine.hpp"
#include "successor_runs.hpp"
#include "type_based_open_list.hpp"

namespace lookahead::planner::detail {

namespace {

// The regular and preferred lists, keyed by the parent's h and holding each expansion's
// successors as one run, and optionally the type-based list (never picked when empty, so
// without type-based exploration this is the two-list alternation).
class LazyOpenLists {
 public:
  LazyOpenLists(bool types, std::uint32_t seed)
      : lists_{RunBucketList(arena_), RunBucketList(arena_)}, use_types_(types), types_(seed) {}
  // The successors of `parent` by `ops`; `preferred` marks the preferred ones (null: none).
  void push(StateId parent, Cost parent_h, Cost parent_g, const std::vector<OperatorId>& ops,
            const PreferredMarks* preferred, const OperatorEffects& effects) {
    const OrderKeys k = GreedyOrdering{}(parent_g, parent_h);
    const std::uint64_t all = arena_.append(ops);
    lists_[0].push(k.primary, k.secondary, parent, all, static_cast<std::uint32_t>(ops.size()));
    if (preferred != nullptr) {
      const std::uint64_t begin = arena_.append(ops, preferred);
      lists_[1].push(k.primary, k.secondary, parent, begin,
                     static_cast<std::uint32_t>(arena_.size() - begin));
    }
    if (use_types_)
      for (OperatorId op : ops) types_.push(parent_h, parent_g + effects.cost(op), {parent, op});
  }
  bool empty() const { return lists_[0].empty() && lists_[1].empty() && types_.empty(); }
  void boost_preferred(std::int64_t amount) { rule_.boost(1, amount); }
  PendingSuccessor pop() {
    const std::size_t pick = rule_.pick([this](std::size_t i) { return !list_empty(i); });
    return pick == 2 ? types_.pop() : lists_[pick].pop();
  }
  std::size_t memory_bytes() const {
    return arena_.memory_bytes() + lists_[0].memory_bytes() + lists_[1].memory_bytes() +
           types_.memory_bytes();
  }

 private:
  bool list_empty(std::size_t i) const { return i == 2 ? types_.empty() : lists_[i].empty(); }

  OperatorArena arena_;
  RunBucketList lists_[2];
  bool use_types_;
  TypeBasedOpenList<PendingSuccessor> types_;
  AlternationRule<3> rule_;
};

class LazyGreedySearch final : public SearchEngine {
 public:
  explicit LazyGreedySearch(SearchContext& ctx)
      : SearchEngine(ctx),
        evaluator_(ctx.task, ctx.options.heuristic, ctx.options.preferred_operators, ctx.stats),
        open_(ctx.options.type_exploration, ctx.options.random_seed),
        state_(ctx.space.make_state()),
        succ_(ctx.space.make_state()),
        preferred_marks_(ctx.task.operators.size()) {}

  std::optional<SearchStatus> initialize() override {
    const auto start = ctx_.start(state_, &evaluator_);
    if (!start) return SearchStatus::Unsolvable;
    ctx_.space.open_initial(start->id, start->h);
    current_ = start->id;
    best_h_ = start->h;
    return std::nullopt;
  }

  // Expands the current state, then makes the next new state popped current.
  std::optional<SearchStatus> step() override {
    if (ctx_.goal(state_)) return ctx_.solved(current_);
    expand();
    if (!fetch_next()) return SearchStatus::Unsolvable;
    return std::nullopt;
  }

  std::size_t memory_bytes() const override {
    return open_.memory_bytes() + evaluator_.memory_bytes();
  }

 private:
  // Pushes a pair per applicable operator of the current state (in state_).
  void expand() {
    ctx_.space.close(current_);
    ++ctx_.stats.expanded;
    ops_.clear();
    ctx_.successors.applicable(state_.bits(), ops_);
    const bool use_preferred = evaluator_.uses_preferred();
    if (use_preferred) preferred_marks_.assign(evaluator_.preferred(current_));
    const SearchNode& node = ctx_.space.node(current_);
    open_.push(current_, node.h, node.g, ops_, use_preferred ? &preferred_marks_ : nullptr,
               ctx_.effects);
  }

  // Pops pairs until one leads to a new state that is not a dead end; false when none is left.
  bool fetch_next() {
    SearchSpace& space = ctx_.space;
    while (!open_.empty()) {
      const PendingSuccessor p = open_.pop();
      space.unpack(p.parent, succ_);
      ctx_.effects.apply(p.op, succ_.bits());
      ++ctx_.stats.generated;
      const StateId id = space.insert(succ_).first;
      if (!space.node(id).is_new()) continue;
      const Cost h = evaluator_.evaluate(id, succ_);
      if (h == kDeadEnd) {
        space.mark_dead_end(id);
        continue;
      }
      space.open(id, p.parent, p.op, Cost{space.node(p.parent).g} + ctx_.effects.cost(p.op), h);
      if (h < best_h_) {
        best_h_ = h;
        if (evaluator_.uses_preferred()) open_.boost_preferred(kPreferredBoost);
      }
      ctx_.report_h(h);
      current_ = id;
      std::swap(state_, succ_);
      return true;
    }
    return false;
  }

  Evaluator evaluator_;
  LazyOpenLists open_;
  FactState state_, succ_;
  std::vector<OperatorId> ops_;
  PreferredMarks preferred_marks_;
  StateId current_ = kNoState;
  Cost best_h_ = kDeadEnd;
};

}  // namespace

std::unique_ptr<SearchEngine> make_lazy_greedy_search(SearchContext& ctx) {
  return std::make_unique<LazyGreedySearch>(ctx);
}

}  // namespace lookahead::planner::detail
