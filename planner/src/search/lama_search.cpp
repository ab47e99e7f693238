// LAMA's first iteration (Richter and Westphal 2010; Fast Downward's lama-first): lazy greedy
// best-first search with two heuristics, FF and landmark count, each with a regular and a
// preferred-operator open list of (parent, operator) pairs keyed by the parent's value. The
// four lists alternate (Fast Downward's rule); every new best value of either heuristic
// boosts both preferred lists by 1000 picks. An operator is preferred when either heuristic
// prefers it. FF sees every action cost plus one, so zero-cost actions do not flatten it; the
// landmark count is path-dependent (landmark_count.hpp): a state's accepted landmarks come
// from the parent that first reached it. The goal test is at expansion, no reopening. With
// SearchOptions::type_exploration (off in the lama-first alias, which is Fast Downward's), a
// type-based list keyed by (FF, g), as in lazy_search, takes its turn with the four.

#include <algorithm>
#include <chrono>

#include "landmark_count.hpp"
#include "landmark_graph.hpp"
#include "lookahead/support/stopwatch.hpp"
#include "open_list.hpp"
#include "preferred_marks.hpp"
#include "search_engine.hpp"
#include "successor_runs.hpp"
#include "type_based_open_list.hpp"

namespace lookahead::planner::detail {

namespace {

LandmarkGraph timed_graph(SearchContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  LandmarkGraph graph(ctx.task, ctx.options.reasonable_orderings, ctx.options.landmarks);
  ctx.stats.landmark_seconds = support::seconds_since(start);
  ctx.stats.landmarks = graph.size();
  ctx.stats.landmark_orderings = graph.num_orderings() + graph.num_reasonable_orderings();
  return graph;
}

GroundTask plus_one_costs(const GroundTask& task) {
  GroundTask t = task;
  for (GroundOperator& op : t.operators) op.cost += 1;
  return t;
}

// The four lists: FF, FF preferred, landmarks, landmarks preferred, holding each expansion's
// successors as one run; with type-based exploration a fifth, keyed by (FF, g), takes its
// turn among them.
class LamaOpenLists {
 public:
  LamaOpenLists(bool types, std::uint32_t seed)
      : lists_{RunBucketList(arena_), RunBucketList(arena_), RunBucketList(arena_),
               RunBucketList(arena_)},
        use_types_(types),
        types_(seed) {}
  // The successors of `parent` by `ops`, of which `preferred` marks the preferred ones.
  void push(StateId parent, Cost ff_key, Cost lm_key, Cost parent_g,
            const std::vector<OperatorId>& ops, const PreferredMarks& preferred,
            const OperatorEffects& effects) {
    const std::uint64_t all = arena_.append(ops);
    const auto n = static_cast<std::uint32_t>(ops.size());
    lists_[0].push(ff_key, 0, parent, all, n);
    lists_[2].push(lm_key, 0, parent, all, n);
    const std::uint64_t begin = arena_.append(ops, &preferred);
    const auto m = static_cast<std::uint32_t>(arena_.size() - begin);
    lists_[1].push(ff_key, 0, parent, begin, m);
    lists_[3].push(lm_key, 0, parent, begin, m);
    if (use_types_)
      for (OperatorId op : ops) types_.push(ff_key, parent_g + effects.cost(op), {parent, op});
  }
  bool empty() const {
    return types_.empty() && std::all_of(std::begin(lists_), std::end(lists_),
                                         [](const auto& l) { return l.empty(); });
  }
  void boost_preferred() {
    rule_.boost(1, kPreferredBoost);
    rule_.boost(3, kPreferredBoost);
  }
  PendingSuccessor pop() {
    const std::size_t pick = rule_.pick([this](std::size_t i) { return !list_empty(i); });
    return pick == kTypes ? types_.pop() : lists_[pick].pop();
  }
  std::size_t memory_bytes() const {
    std::size_t b = arena_.memory_bytes() + types_.memory_bytes();
    for (const auto& l : lists_) b += l.memory_bytes();
    return b;
  }

 private:
  static constexpr std::size_t kTypes = 4;
  bool list_empty(std::size_t i) const { return i == kTypes ? types_.empty() : lists_[i].empty(); }

  OperatorArena arena_;
  RunBucketList lists_[4];
  bool use_types_;
  TypeBasedOpenList<PendingSuccessor> types_;
  AlternationRule<5> rule_;
};

class LamaFirstSearch final : public SearchEngine {
 public:
  explicit LamaFirstSearch(SearchContext& ctx)
      : SearchEngine(ctx),
        plus_one_(plus_one_costs(ctx.task)),
        ff_(make_heuristic(HeuristicKind::FF, plus_one_)),
        graph_(timed_graph(ctx)),
        landmarks_(ctx.task, graph_),
        open_(ctx.options.type_exploration, ctx.options.random_seed),
        state_(ctx.space.make_state()),
        succ_(ctx.space.make_state()),
        marks_(ctx.task.operators.size()) {}

  std::optional<SearchStatus> initialize() override {
    const StateId id = ctx_.start(state_, nullptr)->id;
    ensure(id);
    landmarks_.initial_accepted(state_, accepted(id));
    if (!evaluate(id, state_)) {
      ctx_.stats.initial_h = -1;
      return SearchStatus::Unsolvable;
    }
    ctx_.stats.initial_h = ff_h_[id];
    ctx_.report_h(ff_h_[id]);
    ctx_.space.open_initial(id, ff_h_[id]);
    current_ = id;
    best_ff_ = ff_h_[id];
    best_lm_ = lm_h_[id];
    return std::nullopt;
  }

  std::optional<SearchStatus> step() override {
    if (ctx_.goal(state_)) return ctx_.solved(current_);
    expand();
    if (!fetch_next()) return SearchStatus::Unsolvable;
    return std::nullopt;
  }

  std::size_t memory_bytes() const override {
    return open_.memory_bytes() + accepted_.capacity() * sizeof(std::uint64_t) +
           ff_h_.memory_bytes() + lm_h_.memory_bytes();
  }

 private:
  std::uint64_t* accepted(StateId id) { return accepted_.data() + std::size_t{id} * words(); }
  std::size_t words() const { return landmarks_.words(); }
  void ensure(StateId id) {
    if (accepted_.size() < (std::size_t{id} + 1) * words())
      accepted_.resize(std::max(accepted_.size() * 2, (std::size_t{id} + 1) * words()), 0);
    ff_h_.ensure(std::size_t{id} + 1);
    lm_h_.ensure(std::size_t{id} + 1);
  }

  // Both heuristics for `id` (its accepted set must be set); false for a dead end.
  bool evaluate(StateId id, StateView state) {
    ++ctx_.stats.evaluated;
    ff_preferred_.clear();
    const Cost ff = ff_->evaluate(state.bits(), &ff_preferred_);
    const Cost lm = ff == kDeadEnd ? kDeadEnd : landmarks_.value(accepted(id), state);
    ff_h_[id] = ff;
    lm_h_[id] = lm;
    return ff != kDeadEnd && lm != kDeadEnd;
  }

  void expand() {
    ctx_.space.close(current_);
    ++ctx_.stats.expanded;
    ops_.clear();
    ctx_.successors.applicable(state_.bits(), ops_);
    preferred_ = ff_preferred_;
    landmarks_.preferred(accepted(current_), state_, ops_, preferred_);
    marks_.assign(preferred_);
    open_.push(current_, ff_h_[current_], lm_h_[current_], ctx_.space.node(current_).g, ops_,
               marks_, ctx_.effects);
  }

  bool fetch_next() {
    SearchSpace& space = ctx_.space;
    while (!open_.empty()) {
      const PendingSuccessor p = open_.pop();
      space.unpack(p.parent, succ_);
      ctx_.effects.apply(p.op, succ_.bits());
      ++ctx_.stats.generated;
      const StateId id = space.insert(succ_).first;
      if (!space.node(id).is_new()) continue;
      ensure(id);
      landmarks_.child_accepted(accepted(p.parent), succ_, accepted(id));
      if (!evaluate(id, succ_)) {
        space.mark_dead_end(id);
        continue;
      }
      space.open(id, p.parent, p.op, Cost{space.node(p.parent).g} + ctx_.effects.cost(p.op),
                 ff_h_[id]);
      progress(id);
      current_ = id;
      std::swap(state_, succ_);
      return true;
    }
    return false;
  }

  void progress(StateId id) {
    const bool better = ff_h_[id] < best_ff_ || lm_h_[id] < best_lm_;
    best_ff_ = std::min(best_ff_, ff_h_[id]);
    best_lm_ = std::min(best_lm_, lm_h_[id]);
    if (better) open_.boost_preferred();
    ctx_.report_h(ff_h_[id]);
  }

  GroundTask plus_one_;
  std::unique_ptr<Heuristic> ff_;
  LandmarkGraph graph_;
  LandmarkCount landmarks_;
  LamaOpenLists open_;
  FactState state_, succ_;
  std::vector<OperatorId> ops_, ff_preferred_, preferred_;
  PreferredMarks marks_;
  std::vector<std::uint64_t> accepted_;  // words() per state id
  PerStateData<Cost> ff_h_, lm_h_;
  StateId current_ = kNoState;
  Cost best_ff_ = kDeadEnd, best_lm_ = kDeadEnd;
};

}  // namespace

std::unique_ptr<SearchEngine> make_lama_first_search(SearchContext& ctx) {
  return std::make_unique<LamaFirstSearch>(ctx);
}

}  // namespace lookahead::planner::detail
