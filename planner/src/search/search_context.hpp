#pragma once
// What every search algorithm shares: the task's packed-state machinery, the heuristic,
// statistics, limits and observer, and plan extraction. One SearchContext per search() call.

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "goal_test.hpp"
#include "lookahead/planner/search.hpp"
#include "lookahead/planner/search/heuristic.hpp"
#include "lookahead/planner/search/state_registry.hpp"
#include "lookahead/planner/search/successor_generator.hpp"
#include "search_space.hpp"

namespace lookahead::planner::detail {

class SearchContext {
 public:
  SearchContext(const GroundTask& task, const SearchOptions& options, SearchStatistics& stats);

  const GroundTask& task;
  const SearchOptions& options;
  SearchStatistics& stats;
  StatePacker packer;
  StateRegistry registry;
  SuccessorGenerator successors;
  OperatorEffects effects;
  GoalTest goal;
  std::unique_ptr<Heuristic> heuristic;  // null for breadth-first search
  NodeStore nodes;
  std::size_t words;

  // Registers a fact bitset; makes its node addressable.
  std::pair<StateId, bool> insert(const std::uint64_t* bits) {
    auto r = registry.insert(bits);
    if (r.second) nodes.ensure(registry.size());
    return r;
  }
  // The batched form (see StateRegistry::stage): builds the successor of `state` by each of
  // `ops` into `out` (words + 1 words apiece, so successor i starts at i * (words + 1)) and
  // stages it; then insert_staged(i) inserts the i-th.
  void stage_successors(const std::vector<std::uint64_t>& state, const std::vector<OperatorId>& ops,
                        std::vector<std::uint64_t>& out) {
    const std::size_t stride = words + 1;
    out.resize(ops.size() * stride);
    registry.clear_staged();
    for (std::size_t i = 0; i < ops.size(); ++i) {
      std::uint64_t* bits = out.data() + i * stride;
      std::copy(state.begin(), state.end(), bits);
      effects.apply(ops[i], bits);
      registry.stage(bits);
    }
  }
  std::pair<StateId, bool> insert_staged(std::size_t i) {
    auto r = registry.insert_staged(i);
    if (r.second) nodes.ensure(registry.size());
    return r;
  }
  // Evaluates h, counting it; kDeadEnd for dead ends.
  Cost evaluate(const std::uint64_t* bits, std::vector<OperatorId>* preferred) {
    ++stats.evaluated;
    return heuristic->evaluate(bits, preferred);
  }
  // Cheap most of the time: looks at the clock every 16 calls (a clock read costs ~25 ns,
  // an expansion at least a microsecond; on huge tasks one expansion can take 20 ms, and the
  // limit must still be seen well within the CLI watchdog's one-second grace). Returns the
  // status that ends the search when a limit is hit. open_bytes: the caller's open-list memory.
  std::optional<SearchStatus> check_limits(std::size_t open_bytes) {
    if (options.max_expansions && stats.expanded >= *options.max_expansions)
      return SearchStatus::OutOfTime;
    return check_clock_limits(open_bytes);
  }
  // The time and memory limits only, for checks inside an expansion (the expansion budget
  // is counted in whole expansions).
  std::optional<SearchStatus> check_clock_limits(std::size_t open_bytes) {
    if ((++ticks_ & 15) != 0) return std::nullopt;
    return check_limits_now(open_bytes);
  }
  std::optional<SearchStatus> check_limits_now(std::size_t open_bytes);
  void report_h(Cost h);
  void report_f(Cost f);
  // Follows parent pointers from `goal` to the initial state.
  void extract_plan(StateId goal_state, SearchResult& result);
  static std::int32_t checked_g(Cost g);
  bool wants_preferred() const {
    return options.preferred_operators && heuristic && heuristic->provides_preferred();
  }

 private:
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_progress_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  std::size_t memory_limit_bytes_ = 0;
  std::uint64_t ticks_ = 0;
  Cost best_h_ = kDeadEnd;
  Cost last_f_ = -1;
};

// The algorithms. Each fills result.status, plan and cost; statistics go through ctx.stats.
void breadth_first_search(SearchContext& ctx, SearchResult& result);
void eager_search(SearchContext& ctx, SearchResult& result);  // A*, weighted A*, eager GBF
void lazy_greedy_search(SearchContext& ctx, SearchResult& result);
void enforced_hill_climbing(SearchContext& ctx, SearchResult& result);

}  // namespace lookahead::planner::detail
