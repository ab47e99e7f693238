#pragma once
// Many scenario runs in one go (`executor sweep`): every listed scenario on every listed seed,
// one line a run as it ends and a table per scenario (right / total, replans, mean time per
// phase and step). A run is right when it ends as its scenario expects: the goal reached with
// every fruit truly in the basket in order, the out-of-reach fruit reported (and only it
// left), or the impossible goal proved unreachable before acting.
//
// Exceptions: parse_seed_list()/scenario lists throw std::invalid_argument naming the bad
//  text; a run's own failure is recorded in its result, not thrown.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "lookahead/executor/planning/scenario_runner.hpp"

namespace lookahead::executor {

struct SweepRun {
  std::string scenario;
  std::uint32_t seed = 0;
  Layout layout = Layout::spread;
  bool right = false;
  RunStatus status = RunStatus::world_error;
  std::string why;  // when not right: what was wrong
  int steps = 0, replans = 0, failed_actions = 0;
  PhaseTimes time_sum;  // over the run's steps, seconds
  double wall_seconds = 0;
};

struct SweepOptions {
  std::vector<std::string> scenarios;  // empty: all
  std::vector<std::uint32_t> seeds{1};
  std::optional<Layout> layout;  // unset: each seed's layout
  WorldKind world = WorldKind::simulation;
  std::string data_dir = default_data_dir();
  int jobs = 1;                                     // runs at once
  std::function<void(const SweepRun&)> on_run;      // called as each run ends (in order)
};

// Judges one finished run against its scenario's expectation.
SweepRun judge_run(const ScenarioRunResult& result, double wall_seconds);

std::vector<SweepRun> run_sweep(const SweepOptions& options);

// "basic seed 4 (touching): right (goal reached, 0 replans, ...)" or "... WRONG: why".
std::string format_sweep_line(const SweepRun& run);
// Per scenario: right/total, replans, mean ms per step of detection, localisation,
// estimation, planning, and motion seconds; then the totals, then right/total per layout.
std::string format_sweep_table(const std::vector<SweepRun>& runs);

// "1-50", "3,8,12-14" to seeds. Throws std::invalid_argument.
std::vector<std::uint32_t> parse_seed_list(const std::string& text);

}  // namespace lookahead::executor
