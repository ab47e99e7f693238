// Micro-benchmarks of the search core on real IPC problems (grounded through the facade):
// successor generation, state insertion, each heuristic's evaluation, and whole blind A*
// searches reported as expansions per second (the Fast Downward comparison in
// benchmarks/RESULTS.md).
//
//   bench_planner_search --benchmark_filter=Heuristic
//   bench_planner_search --benchmark_filter=BlindAStar/blocks-8-0

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lookahead/planner/planner.hpp"
#include "lookahead/planner/search/heuristic.hpp"
#include "lookahead/planner/search/state.hpp"
#include "lookahead/planner/search/state_registry.hpp"
#include "lookahead/planner/search/successor_generator.hpp"

namespace {

using namespace lookahead::planner;

struct Problem {
  const char* key;
  const char* domain;
  const char* problem;
};
constexpr Problem kProblems[] = {
    {"blocks-8-0", "blocks/domain.pddl", "blocks/probBLOCKS-8-0.pddl"},
    {"gripper-07", "gripper/domain.pddl", "gripper/prob07.pddl"},
    {"logistics00-6-0", "logistics00/domain.pddl", "logistics00/probLOGISTICS-6-0.pddl"},
    {"depot-05", "depot/domain.pddl", "depot/p05.pddl"},
    {"satellite-20", "satellite/domain.pddl", "satellite/p20-pfile20.pddl"},
    // A large task for the relaxation heuristics: 20,607 operators, 3,877 facts.
    {"logistics98-20", "logistics98/domain.pddl", "logistics98/prob20.pddl"},
};

const Problem& problem_by_key(const std::string& key) {
  for (const auto& p : kProblems)
    if (key == p.key) return p;
  throw std::invalid_argument("unknown benchmark problem " + key);
}

std::string ipc(const char* relative) {
  return std::string(LOOKAHEAD_SOURCE_DIR) + "/benchmarks/ipc/" + relative;
}

const GroundTask& task_for(const std::string& key) {
  static std::map<std::string, std::unique_ptr<GroundTask>> cache;
  auto& slot = cache[key];
  if (!slot) {
    const Problem& p = problem_by_key(key);
    slot = std::make_unique<GroundTask>(
        ground(load_files(ipc(p.domain), ipc(p.problem))).task.value());
  }
  return *slot;
}

// The first `count` states of a breadth-first exploration, as fact bitsets.
const std::vector<FactState>& sample_states(const std::string& key,
                                                             std::size_t count = 2000) {
  static std::map<std::string, std::vector<FactState>> cache;
  auto& states = cache[key];
  if (!states.empty()) return states;
  const GroundTask& task = task_for(key);
  StatePacker packer(task);
  StateRegistry registry(packer);
  SuccessorGenerator generator(task);
  OperatorEffects effects(task);
  FactState bits = FactState::initial(task), succ = bits;
  registry.insert(bits.bits());
  std::vector<OperatorId> ops;
  for (StateId next = 0; next < registry.size() && registry.size() < count; ++next) {
    registry.unpack(next, bits.bits());
    ops.clear();
    generator.applicable(bits.bits(), ops);
    for (OperatorId op : ops) {
      succ = bits;
      effects.apply(op, succ.bits());
      registry.insert(succ.bits());
    }
  }
  for (StateId id = 0; id < registry.size() && id < count; ++id) {
    registry.unpack(id, bits.bits());
    states.push_back(bits);
  }
  return states;
}

void BM_SuccessorGeneration(benchmark::State& state, std::string key) {
  const GroundTask& task = task_for(key);
  const auto& states = sample_states(key);
  SuccessorGenerator generator(task);
  std::vector<OperatorId> ops;
  std::size_t i = 0, total = 0;
  for (auto _ : state) {
    ops.clear();
    generator.applicable(states[i].bits(), ops);
    total += ops.size();
    benchmark::DoNotOptimize(ops.data());
    if (++i == states.size()) i = 0;
  }
  state.counters["ops_per_state"] =
      benchmark::Counter(static_cast<double>(total) / static_cast<double>(state.iterations()));
  state.counters["operators"] = static_cast<double>(task.operators.size());
  state.SetItemsProcessed(state.iterations());
}

void BM_StateInsertion(benchmark::State& state, std::string key) {
  const GroundTask& task = task_for(key);
  const auto& states = sample_states(key);
  StatePacker packer(task);
  for (auto _ : state) {
    StateRegistry registry(packer);
    for (const auto& s : states) benchmark::DoNotOptimize(registry.insert(s.bits()));
    for (const auto& s : states) benchmark::DoNotOptimize(registry.insert(s.bits()));  // hits
  }
  state.counters["bytes_per_state"] = static_cast<double>((packer.packed_bits() + 31) / 32 * 4);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(2 * states.size()));
}

void BM_Heuristic(benchmark::State& state, std::string key, HeuristicKind kind) {
  const GroundTask& task = task_for(key);
  const auto& states = sample_states(key);
  auto h = make_heuristic(kind, task);
  std::vector<OperatorId> preferred;
  std::size_t i = 0;
  for (auto _ : state) {
    preferred.clear();
    benchmark::DoNotOptimize(h->evaluate(states[i].bits(), &preferred));
    if (++i == states.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Search(benchmark::State& state, std::string key, SearchAlgorithm algorithm,
               HeuristicKind kind) {
  const GroundTask& task = task_for(key);
  SearchOptions options;
  options.algorithm = algorithm;
  options.heuristic = kind;
  SearchResult result;
  for (auto _ : state) result = search(task, options);
  if (result.status != SearchStatus::Solved) state.SkipWithError("not solved");
  state.counters["expanded"] = static_cast<double>(result.statistics.expanded);
  state.counters["evaluated"] = static_cast<double>(result.statistics.evaluated);
  state.counters["expansions_per_s"] =
      static_cast<double>(result.statistics.expanded) / result.statistics.search_seconds;
  state.counters["evaluations_per_s"] =
      static_cast<double>(result.statistics.evaluated) / result.statistics.search_seconds;
  state.counters["bytes_per_state"] = static_cast<double>(result.statistics.state_bytes);
  state.counters["cost"] = static_cast<double>(result.cost);
}

const std::pair<const char*, HeuristicKind> kHeuristicNames[] = {
    {"blind", HeuristicKind::Blind}, {"goalcount", HeuristicKind::GoalCount},
    {"hmax", HeuristicKind::HMax},   {"hadd", HeuristicKind::HAdd},
    {"ff", HeuristicKind::FF},       {"lmcut", HeuristicKind::LmCut},
};

int register_all() {
  for (const auto& p : kProblems) {
    const std::string key = p.key;
    benchmark::RegisterBenchmark(("SuccessorGeneration/" + key).c_str(), BM_SuccessorGeneration,
                                 key);
    benchmark::RegisterBenchmark(("StateInsertion/" + key).c_str(), BM_StateInsertion, key);
    for (const auto& [name, kind] : kHeuristicNames)
      benchmark::RegisterBenchmark(("Heuristic/" + std::string(name) + "/" + key).c_str(),
                                   BM_Heuristic, key, kind);
  }
  for (const char* key : {"blocks-8-0", "gripper-07", "logistics00-6-0"})
    benchmark::RegisterBenchmark((std::string("BlindAStar/") + key).c_str(), BM_Search,
                                 std::string(key), SearchAlgorithm::AStar, HeuristicKind::Blind)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  for (const auto& [name, kind] : kHeuristicNames) {
    if (kind == HeuristicKind::Blind) continue;
    benchmark::RegisterBenchmark((std::string("AStar/") + name + "/blocks-8-0").c_str(), BM_Search,
                                 std::string("blocks-8-0"), SearchAlgorithm::AStar, kind)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
  for (const auto& p : kProblems)
    benchmark::RegisterBenchmark((std::string("LazyGreedyFF/") + p.key).c_str(), BM_Search,
                                 std::string(p.key), SearchAlgorithm::LazyGreedy, HeuristicKind::FF)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  return 0;
}
const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
