#pragma once
// Search over a GroundTask: one entry point, options in, SearchResult out.
//
//   SearchOptions options;
//   options.algorithm = SearchAlgorithm::AStar;
//   options.heuristic = HeuristicKind::LmCut;
//   SearchResult result = search(task, options);
//
// Or a configuration by the name users know from Fast Downward:
//
//   SearchOptions lama = *named_configuration("lama");  // LAMA-first, then anytime
//   lama.time_limit = std::chrono::seconds(300);
//
// Search owns its state registry, per-state data and open lists; nothing outlives the call.
//
// Exceptions: search() throws std::invalid_argument for a malformed task or options (a weighted
//  A* weight below 1, fact ids out of range) and std::length_error or std::overflow_error
//  beyond its id and cost ranges; running out of memory or time is a status (OutOfMemory,
//  OutOfTime), not an exception. parse_search_algorithm, parse_heuristic and
//  parse_landmark_generator return nullopt for unknown names; to_string() throws nothing.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lookahead/planner/ground_task.hpp"

namespace lookahead::planner {

enum class SearchAlgorithm {
  BreadthFirst,
  AStar,
  EagerGreedy,
  LazyGreedy,
  WeightedAStar,
  EnforcedHillClimbing,
  LamaFirst,  // LAMA's first iteration: lazy greedy on FF and landmark count (heuristic ignored)
  LamaWeightedAStar,  // LAMA's later iterations: the same as lazy weighted A* (`weight`)
};
enum class HeuristicKind { Blind, GoalCount, HMax, HAdd, FF, LmCut };

// Where lama-first's landmarks come from: RHW back-chaining (Richter, Helmert and Westphal
// 2008: fact and disjunctive landmarks, and those of the domain transition graphs), or h^m
// with m = 1 (Keyder, Richter and Helmert 2010; every fact landmark of the delete relaxation,
// Zhu and Givan's label propagation).
enum class LandmarkGenerator { Rhw, Hm1 };

enum class SearchStatus {
  Solved,
  Unsolvable,       // proved: a complete search exhausted the space, or the relaxation is dead
  Exhausted,        // an incomplete search (e.g. EHC) gave up; says nothing about solvability
  OutOfTime,
  OutOfMemory,
};

struct SearchStatistics {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t evaluated = 0;
  std::uint64_t reopened = 0;
  std::uint64_t registered_states = 0;
  Cost initial_h = 0;
  double search_seconds = 0.0;
  std::size_t state_bytes = 0;  // bytes per stored packed state
  // lama-first: the landmark graph (landmarks, orderings of every kind, build time).
  std::uint64_t landmarks = 0;
  std::uint64_t landmark_orderings = 0;
  double landmark_seconds = 0.0;
};

// Progress events for a user interface; all optional. Called from the search thread.
struct SearchObserver {
  std::function<void(Cost h, std::uint64_t expanded)> on_new_best_h;
  std::function<void(Cost f, std::uint64_t expanded)> on_new_f_layer;
  // Every ~1 s of search: expansions so far and rate.
  std::function<void(std::uint64_t expanded, double expansions_per_second)> on_progress;
  // Anytime search: each plan as it is found, each cheaper than the one before.
  std::function<void(const std::vector<OperatorId>& plan, Cost cost)> on_plan_found;
};

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::LazyGreedy;
  HeuristicKind heuristic = HeuristicKind::FF;
  double weight = 2.0;              // weighted A* and lama-wastar only
  bool preferred_operators = true;  // greedy searches and EHC, with FF (helpful actions)
  // Lazy greedy search and lama-first: also alternate with a type-based open list (random
  // picks among (h, g) buckets), which gets greedy search out of plateaus; seeded, so runs
  // repeat. On by default (its measurements are in benchmarks/RESULTS.md); off in the
  // lama-first and lama named configurations, which are Fast Downward's.
  bool type_exploration = true;
  std::uint32_t random_seed = 1;
  std::optional<std::chrono::duration<double>> time_limit;  // wall clock, from search start
  std::optional<std::size_t> memory_limit_mb;  // limit on the search's own data structures
  // Deterministic budget: the search stops with OutOfTime before expanding state number
  // max_expansions + 1. Unlike a time limit, runs under it repeat exactly (benchmarks use it).
  std::optional<std::uint64_t> max_expansions;
  // Eager searches and LAMA's: successors with path cost >= the bound are not generated.
  std::optional<Cost> cost_bound;
  // Anytime plan improvement: after the first plan, restarting weighted A* with weights 5, 3,
  // 2, 1, each bounded by the best cost so far, until the time limit (or until weight 1
  // exhausts its bounded space, which proves the last plan optimal). After lama-first (the
  // lama configuration) the restarts are LAMA's, lama-wastar with reasonable orderings; after
  // any other search, eager weighted A* with FF.
  bool anytime = false;
  // LAMA's landmark count: a landmark reached before one of its reasonable parents is not yet
  // accepted (Richter and Westphal 2010). Off by default: on benchmarks/ipc it gave cheaper
  // plans but more expansions and no more coverage (benchmarks/RESULTS.md, session 11).
  bool reasonable_orderings = false;
  LandmarkGenerator landmarks = LandmarkGenerator::Rhw;  // lama-first's (see the enum)
  const SearchObserver* observer = nullptr;
};

struct FoundPlan {
  std::vector<OperatorId> plan;
  Cost cost = 0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<OperatorId> plan;  // the best plan found
  Cost cost = 0;
  SearchStatistics statistics;  // summed over all iterations of an anytime search
  std::vector<FoundPlan> plans;  // anytime search: every plan found, strictly improving
};

SearchResult search(const GroundTask& task, const SearchOptions& options);

// Why the options cannot search the task (LM-cut knows no conditional effects or derived
// predicates), or empty when they can; search() throws std::invalid_argument with the reason.
std::string unsupported_configuration(const GroundTask& task, const SearchOptions& options);

// Names for options and statuses, as used on the command line ("astar", "lmcut", ...).
struct AlgorithmInfo {
  SearchAlgorithm algorithm;
  std::string_view name;
  std::string_view description;  // one line, for help texts
};
struct HeuristicInfo {
  HeuristicKind kind;
  std::string_view name;
  std::string_view description;
};
// Every algorithm and heuristic, in the order a help text lists them.
std::span<const AlgorithmInfo> search_algorithms();
std::span<const HeuristicInfo> heuristics();

// Named configurations as Fast Downward's aliases: "lama-first" (LAMA's first iteration) and
// "lama" (the same, then anytime improvement). Other options keep their defaults.
std::optional<SearchOptions> named_configuration(std::string_view alias);
std::span<const std::string_view> configuration_names();
// The front ends' search when none is named: lama-first (to be marked implied, so that lazy
// GBF with FF replaces it where its landmarks cannot run), or lazy GBF when only a heuristic
// is named.
SearchAlgorithm default_search_algorithm(bool heuristic_named);
std::optional<SearchAlgorithm> parse_search_algorithm(const std::string& name);
std::optional<HeuristicKind> parse_heuristic(const std::string& name);
// "rhw" and "hm1", the front ends' names of the landmark generators.
std::span<const std::string_view> landmark_generator_names();
std::optional<LandmarkGenerator> parse_landmark_generator(const std::string& name);
std::string to_string(SearchAlgorithm algorithm);
std::string to_string(HeuristicKind heuristic);
std::string to_string(SearchStatus status);

}  // namespace lookahead::planner
