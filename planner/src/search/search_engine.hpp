#pragma once
// What one search() call shares, and the interface of its algorithms.
//
// SearchContext: the task, options, statistics and result; the search space; successor
// generation and the goal test; the start-up block every heuristic search begins with; the
// limits and the observer. SearchEngine: one algorithm as a small object. search() calls
// initialize() once and then step() until one returns a final status, checking the limits
// (and reporting progress) before every step; an algorithm whose single step can be long
// (an expansion that evaluates thousands of successors) also calls check_clock_limits().

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "evaluator.hpp"
#include "goal_test.hpp"
#include "lookahead/planner/search.hpp"
#include "lookahead/planner/search/successor_generator.hpp"
#include "search_space.hpp"

namespace lookahead::planner::detail {

// Fast Downward's boost of the preferred-operator lists when a search makes progress.
constexpr std::int64_t kPreferredBoost = 1000;

// A lazy search's open-list entry: the successor is generated only when it is popped.
struct PendingSuccessor {
  StateId parent;
  OperatorId op;
};

class SearchContext {
 public:
  SearchContext(const GroundTask& task, const SearchOptions& options, SearchResult& result);

  const GroundTask& task;
  const SearchOptions& options;
  SearchResult& result;
  SearchStatistics& stats;
  SearchSpace space;
  SuccessorGenerator successors;
  OperatorEffects effects;
  GoalTest goal;

  // The start-up block: writes the initial state into `state` and registers it; with an
  // evaluator, evaluates it, records the initial h and reports it. Returns nullopt when the
  // initial state is a dead end (the search then ends Unsolvable).
  struct Start {
    StateId id;
    Cost h;
  };
  std::optional<Start> start(FactState& state, Evaluator* evaluator);
  // Traces the plan to `goal_state` into the result; returns Solved.
  SearchStatus solved(StateId goal_state);

  // The expansion budget, time and memory limits, and the progress report. The clock is read
  // every 16th call (a clock read costs ~25 ns, an expansion at least a microsecond).
  // other_bytes: the algorithm's memory beyond the search space.
  std::optional<SearchStatus> check_limits(std::size_t other_bytes) {
    if (options.max_expansions && stats.expanded >= *options.max_expansions)
      return SearchStatus::OutOfTime;
    return check_clock_limits(other_bytes);
  }
  // The time and memory limits only (the expansion budget counts whole expansions).
  std::optional<SearchStatus> check_clock_limits(std::size_t other_bytes) {
    if ((++ticks_ & 15) != 0) return std::nullopt;
    return check_limits_now(other_bytes);
  }
  std::optional<SearchStatus> check_limits_now(std::size_t other_bytes);
  // Observer events: a new best h, a new f layer (each reported when it improves).
  void report_h(Cost h);
  void report_f(Cost f);

 private:
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_progress_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  std::size_t memory_limit_bytes_ = 0;
  std::uint64_t ticks_ = 0;
  Cost best_h_ = kDeadEnd;
  Cost last_f_ = -1;
};

class SearchEngine {
 public:
  explicit SearchEngine(SearchContext& ctx) : ctx_(ctx) {}
  virtual ~SearchEngine() = default;
  SearchEngine(const SearchEngine&) = delete;
  SearchEngine& operator=(const SearchEngine&) = delete;

  // Set-up from the initial state; a status when the search is already decided.
  virtual std::optional<SearchStatus> initialize() = 0;
  // One step, usually one expansion; a status when the search is decided.
  virtual std::optional<SearchStatus> step() = 0;
  // Memory held beyond the search space (open lists, evaluator, the algorithm's own data).
  virtual std::size_t memory_bytes() const = 0;

 protected:
  SearchContext& ctx_;
};

// The algorithms (one file each). Eager search covers A*, weighted A* and eager greedy search.
std::unique_ptr<SearchEngine> make_breadth_first_search(SearchContext& ctx);
std::unique_ptr<SearchEngine> make_eager_search(SearchContext& ctx);
std::unique_ptr<SearchEngine> make_lazy_greedy_search(SearchContext& ctx);
std::unique_ptr<SearchEngine> make_enforced_hill_climbing(SearchContext& ctx);
std::unique_ptr<SearchEngine> make_lama_search(SearchContext& ctx);  // both LAMA searches

}  // namespace lookahead::planner::detail
