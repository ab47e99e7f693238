#include "lookahead/planner/search.hpp"

#include <algorithm>
#include <new>
#include <stdexcept>

#include "lookahead/support/stopwatch.hpp"
#include "search_engine.hpp"

namespace lookahead::planner {

namespace detail {

SearchContext::SearchContext(const GroundTask& t, const SearchOptions& o, SearchResult& r)
    : task(t),
      options(o),
      result(r),
      stats(r.statistics),
      space(t),
      successors(t),
      effects(t),
      goal(t),
      start_(std::chrono::steady_clock::now()),
      last_progress_(start_) {
  if (o.time_limit)
    deadline_ =
        start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(*o.time_limit);
  if (o.memory_limit_mb) memory_limit_bytes_ = *o.memory_limit_mb * std::size_t{1024} * 1024;
  stats.state_bytes = space.bytes_per_state();
}

std::optional<SearchContext::Start> SearchContext::start(FactState& state, Evaluator* evaluator) {
  state = FactState::initial(task);
  effects.evaluate_axioms(state.bits());
  const StateId id = space.insert(state).first;
  if (!evaluator) return Start{id, 0};
  const Cost h = evaluator->evaluate(id, state);
  stats.initial_h = h == kDeadEnd ? -1 : h;
  if (h == kDeadEnd) return std::nullopt;
  report_h(h);
  return Start{id, h};
}

SearchStatus SearchContext::solved(StateId goal_state) {
  space.trace_path(goal_state, task, result);
  return SearchStatus::Solved;
}

std::optional<SearchStatus> SearchContext::check_limits_now(std::size_t other_bytes) {
  const auto now = std::chrono::steady_clock::now();
  if (deadline_ && now >= *deadline_) return SearchStatus::OutOfTime;
  if (memory_limit_bytes_ != 0 && space.memory_bytes() + other_bytes > memory_limit_bytes_)
    return SearchStatus::OutOfMemory;
  if (options.observer && options.observer->on_progress &&
      now - last_progress_ >= std::chrono::seconds(1)) {
    last_progress_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    options.observer->on_progress(
        stats.expanded, seconds > 0 ? static_cast<double>(stats.expanded) / seconds : 0.0);
  }
  return std::nullopt;
}

void SearchContext::report_h(Cost h) {
  if (h >= best_h_) return;
  best_h_ = h;
  if (options.observer && options.observer->on_new_best_h)
    options.observer->on_new_best_h(h, stats.expanded);
}

void SearchContext::report_f(Cost f) {
  if (f <= last_f_) return;
  last_f_ = f;
  if (options.observer && options.observer->on_new_f_layer)
    options.observer->on_new_f_layer(f, stats.expanded);
}

namespace {

std::unique_ptr<SearchEngine> make_engine(SearchContext& ctx) {
  switch (ctx.options.algorithm) {
    case SearchAlgorithm::BreadthFirst:
      return make_breadth_first_search(ctx);
    case SearchAlgorithm::AStar:
    case SearchAlgorithm::WeightedAStar:
    case SearchAlgorithm::EagerGreedy:
      return make_eager_search(ctx);
    case SearchAlgorithm::LazyGreedy:
      return make_lazy_greedy_search(ctx);
    case SearchAlgorithm::EnforcedHillClimbing:
      return make_enforced_hill_climbing(ctx);
    case SearchAlgorithm::LamaFirst:
    case SearchAlgorithm::LamaWeightedAStar:
      return make_lama_search(ctx);
  }
  throw std::invalid_argument("search: unknown algorithm");
}

// initialize(), then step() until the search is decided, checking the limits before each step.
SearchStatus run(SearchContext& ctx, SearchEngine& engine) {
  if (auto status = engine.initialize()) return *status;
  while (true) {
    if (auto stop = ctx.check_limits(engine.memory_bytes())) return *stop;
    if (auto status = engine.step()) return *status;
  }
}

}  // namespace

}  // namespace detail

namespace {

// One search, without anytime improvement.
SearchResult search_once(const GroundTask& task, const SearchOptions& options) {
  SearchResult result;
  const auto start = std::chrono::steady_clock::now();
  try {
    detail::SearchContext ctx(task, options, result);
    auto engine = detail::make_engine(ctx);
    result.status = detail::run(ctx, *engine);
    if (result.status != SearchStatus::Solved) {
      result.plan.clear();
      result.cost = 0;
    }
    result.statistics.registered_states = ctx.space.size();
  } catch (const std::bad_alloc&) {
    result.status = SearchStatus::OutOfMemory;
    result.plan.clear();
    result.cost = 0;
  }
  result.statistics.search_seconds = support::seconds_since(start);
  return result;
}

void add_statistics(SearchStatistics& total, const SearchStatistics& s) {
  total.expanded += s.expanded;
  total.generated += s.generated;
  total.evaluated += s.evaluated;
  total.reopened += s.reopened;
  total.registered_states += s.registered_states;
}

// Records a plan that improves on the result's: into plans, and to the observer.
void record_plan(SearchResult& result, const SearchOptions& options) {
  result.plans.push_back(FoundPlan{result.plan, result.cost});
  if (options.observer && options.observer->on_plan_found)
    options.observer->on_plan_found(result.plan, result.cost);
}

// The restarts' search: LAMA's lazy weighted A* after lama-first (its landmark count with
// reasonable orderings, as LAMA's), else eager weighted A* with FF.
SearchOptions restart_options(const SearchOptions& options, double weight) {
  SearchOptions o = options;
  o.anytime = false;
  o.weight = weight;
  if (options.algorithm == SearchAlgorithm::LamaFirst ||
      options.algorithm == SearchAlgorithm::LamaWeightedAStar) {
    o.algorithm = SearchAlgorithm::LamaWeightedAStar;
    o.reasonable_orderings = true;
    return o;
  }
  o.algorithm = weight == 1.0 ? SearchAlgorithm::AStar : SearchAlgorithm::WeightedAStar;
  o.heuristic = HeuristicKind::FF;
  return o;
}

// Restarting weighted A*, weights 5, 3, 2, 1, each bounded by the best cost so far. A plan
// moves on to the next weight (weight 1 repeats); an exhausted bounded space does too (with
// weight 1 that proves the best plan optimal, and the search ends); a limit ends it.
void improve(const GroundTask& task, const SearchOptions& options, SearchResult& result,
             std::chrono::steady_clock::time_point start) {
  for (const double weight : {5.0, 3.0, 2.0, 1.0}) {
    while (true) {
      SearchOptions o = restart_options(options, weight);
      o.cost_bound = result.cost;
      if (options.time_limit) {
        o.time_limit = *options.time_limit - (std::chrono::steady_clock::now() - start);
        if (o.time_limit->count() <= 0) return;
      }
      const SearchResult r = search_once(task, o);
      add_statistics(result.statistics, r.statistics);
      if (r.status == SearchStatus::OutOfTime || r.status == SearchStatus::OutOfMemory) return;
      if (r.status != SearchStatus::Solved || r.cost >= result.cost) break;
      result.plan = r.plan;
      result.cost = r.cost;
      record_plan(result, options);
      if (weight != 1.0) break;
    }
  }
}

}  // namespace

std::string unsupported_configuration(const GroundTask& task, const SearchOptions& options) {
  const bool heuristic_used = options.algorithm != SearchAlgorithm::BreadthFirst &&
                              options.algorithm != SearchAlgorithm::LamaFirst &&
                              options.algorithm != SearchAlgorithm::LamaWeightedAStar;
  if (!task.has_conditional_effects() && !task.has_axioms()) return {};
  const std::string feature = !task.has_axioms() ? "conditional effects"
                              : task.has_conditional_effects()
                                  ? "conditional effects and derived predicates"
                                  : "derived predicates";
  if (heuristic_used && options.heuristic == HeuristicKind::LmCut) {
    return "lmcut with " + feature + "; use hmax for optimal plans, or ff";
  }
  return {};
}

SearchResult search(const GroundTask& task, const SearchOptions& options) {
  if (const std::string reason = unsupported_configuration(task, options); !reason.empty())
    throw std::invalid_argument("search: not supported: " + reason);
  if (task.operators.size() >= detail::SearchNode::kNoOp)
    throw std::length_error("search: too many operators for 30-bit operator ids");
  if ((options.algorithm == SearchAlgorithm::WeightedAStar ||
       options.algorithm == SearchAlgorithm::LamaWeightedAStar) &&
      !(options.weight >= 1.0 && options.weight <= 1e6))
    throw std::invalid_argument("search: weighted A* needs a weight in [1, 1e6]");
  const auto start = std::chrono::steady_clock::now();
  SearchResult result = search_once(task, options);
  if (!options.anytime || result.status != SearchStatus::Solved) return result;
  record_plan(result, options);
  improve(task, options, result, start);
  result.statistics.search_seconds = support::seconds_since(start);
  return result;
}

namespace {
constexpr AlgorithmInfo kAlgorithms[] = {
    {SearchAlgorithm::BreadthFirst, "bfs", "breadth-first search, goal test at generation"},
    {SearchAlgorithm::AStar, "astar", "A* (f = g + h), optimal with an admissible heuristic"},
    {SearchAlgorithm::EagerGreedy, "gbf", "eager greedy best-first search on h"},
    {SearchAlgorithm::LazyGreedy, "lazy-gbf",
     "lazy greedy best-first search with preferred operators and type-based exploration"},
    {SearchAlgorithm::WeightedAStar, "wastar", "weighted A* (f = g + w * h, --weight)"},
    {SearchAlgorithm::EnforcedHillClimbing, "ehc",
     "enforced hill-climbing (FF's search; incomplete)"},
    {SearchAlgorithm::LamaFirst, "lama-first",
     "LAMA's first iteration: lazy greedy on FF and landmark count with preferred operators"},
    {SearchAlgorithm::LamaWeightedAStar, "lama-wastar",
     "LAMA's later iterations: lazy weighted A* (--weight) on FF and landmark count"},
};
constexpr HeuristicInfo kHeuristics[] = {
    {HeuristicKind::Blind, "blind", "0 in goal states, else the cheapest action cost"},
    {HeuristicKind::GoalCount, "goalcount", "number of unsatisfied goals"},
    {HeuristicKind::HMax, "hmax", "max-cost delete relaxation (admissible)"},
    {HeuristicKind::HAdd, "hadd", "additive delete relaxation"},
    {HeuristicKind::FF, "ff", "FF's relaxed plan cost, with helpful actions"},
    {HeuristicKind::LmCut, "lmcut", "landmark-cut (admissible)"},
};
}  // namespace

std::span<const AlgorithmInfo> search_algorithms() { return kAlgorithms; }
std::span<const HeuristicInfo> heuristics() { return kHeuristics; }

constexpr std::string_view kConfigurations[] = {"lama-first", "lama"};

std::span<const std::string_view> configuration_names() { return kConfigurations; }

SearchAlgorithm default_search_algorithm(bool heuristic_named) {
  return heuristic_named ? SearchAlgorithm::LazyGreedy : SearchAlgorithm::LamaFirst;
}

std::optional<SearchOptions> named_configuration(std::string_view alias) {
  if (alias != "lama-first" && alias != "lama") return std::nullopt;
  SearchOptions o;
  o.algorithm = SearchAlgorithm::LamaFirst;
  o.heuristic = HeuristicKind::FF;
  o.preferred_operators = true;
  o.anytime = alias == "lama";
  o.type_exploration = false;  // Fast Downward's lama-first has no type-based list
  return o;
}

std::optional<SearchAlgorithm> parse_search_algorithm(const std::string& name) {
  for (const auto& a : kAlgorithms)
    if (name == a.name) return a.algorithm;
  return std::nullopt;
}

constexpr std::string_view kLandmarkGenerators[] = {"rhw", "hm1"};  // LandmarkGenerator's order

std::span<const std::string_view> landmark_generator_names() {
  return kLandmarkGenerators;
}

std::optional<LandmarkGenerator> parse_landmark_generator(const std::string& name) {
  if (name == kLandmarkGenerators[0]) return LandmarkGenerator::Rhw;
  if (name == kLandmarkGenerators[1]) return LandmarkGenerator::Hm1;
  return std::nullopt;
}

std::optional<HeuristicKind> parse_heuristic(const std::string& name) {
  for (const auto& h : kHeuristics)
    if (name == h.name) return h.kind;
  return std::nullopt;
}

std::string to_string(SearchAlgorithm algorithm) {
  for (const auto& a : kAlgorithms)
    if (a.algorithm == algorithm) return std::string(a.name);
  return "unknown";
}

std::string to_string(HeuristicKind heuristic) {
  for (const auto& h : kHeuristics)
    if (h.kind == heuristic) return std::string(h.name);
  return "unknown";
}

std::string to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::Solved:
      return "solved";
    case SearchStatus::Unsolvable:
      return "unsolvable";
    case SearchStatus::Exhausted:
      return "exhausted";
    case SearchStatus::OutOfTime:
      return "out-of-time";
    case SearchStatus::OutOfMemory:
      return "out-of-memory";
  }
  return "unknown";
}

}  // namespace lookahead::planner
