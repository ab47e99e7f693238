// Enforced hill-climbing (Hoffmann & Nebel's FF): from the current state, a breadth-first
// search for any state with strictly lower h (or a goal state); the path to it extends the
// plan and it becomes the current state. With preferred operators (FF's helpful actions) the
// breadth-first search follows only the helpful actions of each state. When a breadth-first
// search exhausts without improvement, EHC is stuck: status Exhausted (it is incomplete, so
// this proves nothing).
//
// Each breadth-first search (a phase) has its own visited set (a phase stamp per state id)
// and its own tree of entries; states are registered once for the whole run, and the
// evaluator keeps their h and helpful actions across phases. The plan lives in the search
// space: the states on it are closed nodes whose parents lead back to the initial state, and
// each improving path is appended there (commit_path), so the result is traced like any
// other search's. A path that comes back to a state already on the plan closes a loop; the
// loop is cut out, which keeps the plan a simple path.

#include "search_engine.hpp"

namespace lookahead::planner::detail {

namespace {

struct Entry {
  StateId state;
  std::uint32_t parent;  // index into the phase's entries, kNoEntry for the root
  OperatorId op;
};
constexpr std::uint32_t kNoEntry = 0xffffffffu;

class EnforcedHillClimbing final : public SearchEngine {
 public:
  explicit EnforcedHillClimbing(SearchContext& ctx)
      : SearchEngine(ctx),
        evaluator_(ctx.task, ctx.options.heuristic, ctx.options.preferred_operators, ctx.stats),
        state_(ctx.space.make_state()),
        succ_(ctx.space.make_state()) {}

  std::optional<SearchStatus> initialize() override {
    const auto start = ctx_.start(state_, &evaluator_);
    if (!start) return SearchStatus::Unsolvable;
    current_ = start->id;
    current_h_ = start->h;
    ctx_.space.open_initial(current_, current_h_);
    ctx_.space.close(current_);  // on the plan
    return begin_phase();
  }

  // Expands the next entry of the phase's breadth-first search.
  std::optional<SearchStatus> step() override {
    const std::uint32_t improved = expand(head_++);
    if (improved != kNoEntry) {
      commit_path(improved);
      ctx_.report_h(current_h_);
      return begin_phase();
    }
    if (head_ == entries_.size()) return SearchStatus::Exhausted;
    return std::nullopt;
  }

  std::size_t memory_bytes() const override {
    return entries_.capacity() * sizeof(Entry) + stamp_.capacity() * sizeof(std::uint32_t) +
           evaluator_.memory_bytes();
  }

 private:
  // Solved when the current state is a goal; otherwise starts a breadth-first search from it.
  std::optional<SearchStatus> begin_phase() {
    ctx_.space.unpack(current_, state_);
    if (ctx_.goal(state_)) return ctx_.solved(current_);
    ++phase_;
    entries_.clear();
    entries_.push_back(Entry{current_, kNoEntry, 0});
    head_ = 0;
    if (stamp_.size() < ctx_.space.size()) stamp_.resize(ctx_.space.size() * 2, 0);
    stamp_[current_] = phase_;
    return std::nullopt;
  }

  // Expands entries_[index]; returns the index of an improving successor, or kNoEntry.
  std::uint32_t expand(std::size_t index) {
    const Entry e = entries_[index];
    SearchSpace& space = ctx_.space;
    space.unpack(e.state, state_);
    ++ctx_.stats.expanded;
    ops_.clear();
    if (evaluator_.uses_preferred()) {
      const auto preferred = evaluator_.preferred(e.state);
      ops_.assign(preferred.begin(), preferred.end());
    } else {
      ctx_.successors.applicable(state_.bits(), ops_);
    }
    for (OperatorId op : ops_) {
      succ_ = state_;
      ctx_.effects.apply(op, succ_.bits());
      ++ctx_.stats.generated;
      const StateId id = space.insert(succ_).first;
      if (stamp_.size() <= id) stamp_.resize(std::max<std::size_t>(id + 1, stamp_.size() * 2), 0);
      if (stamp_[id] == phase_) continue;
      stamp_[id] = phase_;
      if (space.node(id).is_dead_end()) continue;
      const Cost h = evaluator_.evaluate(id, succ_);
      if (h == kDeadEnd) {
        space.mark_dead_end(id);
        continue;
      }
      entries_.push_back(Entry{id, static_cast<std::uint32_t>(index), op});
      // A goal state ends the plateau search even when h does not show it (blind, or
      // zero-cost operators).
      if (h < current_h_ || ctx_.goal(succ_)) {
        current_h_ = h;
        return static_cast<std::uint32_t>(entries_.size() - 1);
      }
    }
    return kNoEntry;
  }

  // Appends the phase's path from its root to entries_[improved] to the plan.
  void commit_path(std::uint32_t improved) {
    path_.clear();
    for (std::uint32_t i = improved; entries_[i].parent != kNoEntry; i = entries_[i].parent)
      path_.push_back(i);
    SearchSpace& space = ctx_.space;
    for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
      const Entry& e = entries_[*it];
      const StateId parent = entries_[e.parent].state;
      if (space.node(e.state).is_closed()) {
        // Back at a state of the plan: drop the loop from it to `parent`.
        for (StateId s = parent; s != e.state; s = space.node(s).parent) space.unclose(s);
        continue;
      }
      space.open(e.state, parent, e.op, Cost{space.node(parent).g} + ctx_.effects.cost(e.op),
                 evaluator_.known_h(e.state));
      space.close(e.state);
    }
    current_ = entries_[improved].state;
  }

  Evaluator evaluator_;
  FactState state_, succ_;
  std::vector<OperatorId> ops_;
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> path_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t phase_ = 0;
  std::size_t head_ = 0;
  StateId current_ = kNoState;
  Cost current_h_ = 0;
};

}  // namespace

std::unique_ptr<SearchEngine> make_enforced_hill_climbing(SearchContext& ctx) {
  return std::make_unique<EnforcedHillClimbing>(ctx);
}

}  // namespace lookahead::planner::detail
