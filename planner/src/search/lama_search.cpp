// LAMA's searches (Richter and Westphal 2010; Fast Downward's lama-first and lama): lazy
// best-first search with two heuristics, FF and landmark count, each with a regular and a
// preferred-operator open list of (parent, operator) pairs. The four lists alternate (Fast
// Downward's rule); every new best value of either heuristic boosts both preferred lists by
// 1000 picks. An operator is preferred when either heuristic prefers it. The landmark count is
// path-dependent (landmark_count.hpp): a state's accepted landmarks come from the parent that
// first reached it. The goal test is at expansion; successors at or above the cost bound are
// not generated.
//
// lama-first, the first iteration, is greedy: the lists are keyed by the parent's values, a
// state is never reopened, FF sees every action cost plus one (so zero-cost actions do not
// flatten it) and every landmark counts 1. With SearchOptions::type_exploration (off in the
// lama-first alias, which is Fast Downward's), a type-based list keyed by (FF, g), as in
// lazy_search, takes its turn with the four.
//
// lama-wastar, the later iterations, is lazy weighted A*: a successor's key is its g plus w
// times the parent's value, and a cheaper path to a closed state reopens it, its accepted
// landmarks then being those accepted along both paths. As in Fast Downward's lama, the
// heuristics see the real costs on a unit-cost task and the costs plus one otherwise, and a
// landmark counts its cheapest achiever's cost.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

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
  ctx.stats.landmark_orderings =
      graph.num_orderings() + graph.num_natural_orderings() + graph.num_reasonable_orderings();
  return graph;
}

bool unit_cost(const GroundTask& task) {
  return std::all_of(task.operators.begin(), task.operators.end(),
                     [](const GroundOperator& op) { return op.cost == 1; });
}

// The costs the heuristics see (see the file comment).
struct LamaCosts {
  bool plus_one;
  LandmarkWeights landmarks;
};

LamaCosts lama_costs(const GroundTask& task, bool weighted) {
  if (!weighted) return {true, {}};
  const bool plus_one = !unit_cost(task);
  return {plus_one, {true, plus_one ? 1 : 0}};
}

GroundTask plus_one_costs(const GroundTask& task) {
  GroundTask t = task;
  for (GroundOperator& op : t.operators) op.cost += 1;
  return t;
}

// How a successor's key comes from its parent's heuristic value: the value itself (greedy),
// or the successor's g plus `weight` times it (weighted A*).
struct LamaKey {
  double weight = 0.0;  // 0: greedy
  bool greedy() const { return weight == 0.0; }
  Cost parent_part(Cost h) const {
    return greedy() ? h : static_cast<Cost>(std::llround(weight * static_cast<double>(h)));
  }
};

// The four lists: FF, FF preferred, landmarks, landmarks preferred, holding each expansion's
// successors as runs of one key (one run per expansion when greedy); with type-based
// exploration a fifth, keyed by (FF, g), takes its turn among them.
class LamaOpenLists {
 public:
  LamaOpenLists(LamaKey key, bool types, std::uint32_t seed)
      : lists_{RunBucketList(arena_), RunBucketList(arena_), RunBucketList(arena_),
               RunBucketList(arena_)},
        key_(key),
        use_types_(types),
        types_(seed) {}
  // The successors of `parent` by `ops`, of which `preferred` marks the preferred ones.
  void push(StateId parent, Cost ff, Cost lm, Cost parent_g, const std::vector<OperatorId>& ops,
            const PreferredMarks& preferred, const OperatorEffects& effects) {
    const std::uint64_t all = arena_.append(ops);
    const std::uint64_t pref = arena_.append(ops, &preferred);
    const std::uint64_t end = arena_.size();
    const Cost g = key_.greedy() ? 0 : parent_g;
    push_runs(lists_[0], key_.parent_part(ff), g, parent, all, pref, effects);
    push_runs(lists_[2], key_.parent_part(lm), g, parent, all, pref, effects);
    push_runs(lists_[1], key_.parent_part(ff), g, parent, pref, end, effects);
    push_runs(lists_[3], key_.parent_part(lm), g, parent, pref, end, effects);
    if (use_types_)
      for (OperatorId op : ops) types_.push(ff, parent_g + effects.cost(op), {parent, op});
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

  // Arena range [begin, end) into `list` as runs of equal key: `base` when greedy, else
  // base + parent_g + the operator's cost.
  void push_runs(RunBucketList& list, Cost base, Cost parent_g, StateId parent, std::uint64_t begin,
                 std::uint64_t end, const OperatorEffects& effects) {
    if (key_.greedy()) {
      list.push(base, 0, parent, begin, static_cast<std::uint32_t>(end - begin));
      return;
    }
    while (begin < end) {
      const Cost cost = effects.cost(arena_[begin]);
      std::uint64_t next = begin + 1;
      while (next < end && effects.cost(arena_[next]) == cost) ++next;
      list.push(base + parent_g + cost, 0, parent, begin, static_cast<std::uint32_t>(next - begin));
      begin = next;
    }
  }

  OperatorArena arena_;
  RunBucketList lists_[4];
  LamaKey key_;
  bool use_types_;
  TypeBasedOpenList<PendingSuccessor> types_;
  AlternationRule<5> rule_;
};

class LamaSearch final : public SearchEngine {
 public:
  LamaSearch(SearchContext& ctx, LamaKey key)
      : SearchEngine(ctx),
        key_(key),
        costs_(lama_costs(ctx.task, !key.greedy())),
        plus_one_(costs_.plus_one ? std::optional<GroundTask>(plus_one_costs(ctx.task))
                                  : std::nullopt),
        ff_(make_heuristic(HeuristicKind::FF, plus_one_ ? *plus_one_ : ctx.task)),
        graph_(timed_graph(ctx)),
        landmarks_(ctx.task, graph_, costs_.landmarks),
        open_(key, key.greedy() && ctx.options.type_exploration, ctx.options.random_seed),
        state_(ctx.space.make_state()),
        succ_(ctx.space.make_state()),
        marks_(ctx.task.operators.size()),
        merged_(landmarks_.words()) {}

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
    const Cost g = ctx_.space.node(current_).g;
    if (const auto& bound = ctx_.options.cost_bound)
      std::erase_if(ops_, [&](OperatorId op) { return g + ctx_.effects.cost(op) >= *bound; });
    preferred_ = ff_preferred_;
    landmarks_.preferred(accepted(current_), state_, ops_, preferred_);
    marks_.assign(preferred_);
    open_.push(current_, ff_h_[current_], lm_h_[current_], g, ops_, marks_, ctx_.effects);
  }

  // The next state to expand: a new one, or with weighted A* a closed one reached by a
  // cheaper path. False when the lists run out.
  bool fetch_next() {
    SearchSpace& space = ctx_.space;
    while (!open_.empty()) {
      const PendingSuccessor p = open_.pop();
      space.unpack(p.parent, succ_);
      ctx_.effects.apply(p.op, succ_.bits());
      ++ctx_.stats.generated;
      const StateId id = space.insert(succ_).first;
      const Cost g = Cost{space.node(p.parent).g} + ctx_.effects.cost(p.op);
      const SearchNode& node = space.node(id);
      const bool reopen = !key_.greedy() && node.is_closed() && g < node.g;
      if (!node.is_new() && !reopen) continue;
      if (!reach(p, id, reopen)) continue;
      if (reopen) {
        space.reopen(id, p.parent, p.op, g);
        ++ctx_.stats.reopened;
      } else {
        space.open(id, p.parent, p.op, g, ff_h_[id]);
      }
      progress(id);
      current_ = id;
      std::swap(state_, succ_);
      return true;
    }
    return false;
  }

  // Sets the accepted landmarks of `id` (in succ_) reached by `p` and evaluates it; false
  // (marking it) for a dead end.
  bool reach(const PendingSuccessor& p, StateId id, bool again) {
    if (!again) {
      ensure(id);
      landmarks_.child_accepted(accepted(p.parent), succ_, accepted(id));
    } else {
      landmarks_.child_accepted(accepted(p.parent), succ_, merged_.data());
      std::uint64_t* mine = accepted(id);
      for (std::size_t w = 0; w < words(); ++w) mine[w] &= merged_[w];
    }
    if (evaluate(id, succ_)) return true;
    ctx_.space.mark_dead_end(id);
    return false;
  }

  void progress(StateId id) {
    const bool better = ff_h_[id] < best_ff_ || lm_h_[id] < best_lm_;
    best_ff_ = std::min(best_ff_, ff_h_[id]);
    best_lm_ = std::min(best_lm_, lm_h_[id]);
    if (better) open_.boost_preferred();
    ctx_.report_h(ff_h_[id]);
  }

  LamaKey key_;
  LamaCosts costs_;
  std::optional<GroundTask> plus_one_;
  std::unique_ptr<Heuristic> ff_;
  LandmarkGraph graph_;
  LandmarkCount landmarks_;
  LamaOpenLists open_;
  FactState state_, succ_;
  std::vector<OperatorId> ops_, ff_preferred_, preferred_;
  PreferredMarks marks_;
  std::vector<std::uint64_t> accepted_;  // words() per state id
  std::vector<std::uint64_t> merged_;    // scratch: the accepted set by a cheaper path
  PerStateData<Cost> ff_h_, lm_h_;
  StateId current_ = kNoState;
  Cost best_ff_ = kDeadEnd, best_lm_ = kDeadEnd;
};

}  // namespace

std::unique_ptr<SearchEngine> make_lama_search(SearchContext& ctx) {
  const bool weighted = ctx.options.algorithm == SearchAlgorithm::LamaWeightedAStar;
  return std::make_unique<LamaSearch>(ctx, LamaKey{weighted ? ctx.options.weight : 0.0});
}

}  // namespace lookahead::planner::detail
