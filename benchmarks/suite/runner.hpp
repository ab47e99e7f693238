// Runs a suite: every (problem, configuration) pair not yet in the results, each in its own
// process under the limits, its plan validated with `planner validate`, its record appended.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "configs.hpp"
#include "results.hpp"
#include "suite_spec.hpp"

namespace lookahead::suite {

struct RunOptions {
  std::vector<Problem> problems;
  std::vector<Config> configs;
  double time_limit_s = 300;
  std::uint64_t memory_limit_mb = 8192;
  int jobs = 1;
  std::filesystem::path out_dir;
  std::filesystem::path planner;    // our planner, for Kind::planner configs and {planner}
  std::filesystem::path validator;  // run as VALIDATOR validate DOMAIN PROBLEM PLAN
  bool limit_address_space = true;  // RLIMIT_AS in the child besides the RSS watchdog
  bool stop_after_failure = false;
  bool progress = false;            // progress on stderr: a bar on a terminal, else lines
  double validate_time_limit_s = 300;
};

// The validator's time limit for runs with this planner time limit (both back ends).
inline double validation_time_limit(double time_limit_s) {
  return time_limit_s > 10 ? time_limit_s : 10;
}

struct RunSummary {
  std::size_t planned = 0;           // pairs in the suite
  std::size_t already_done = 0;      // found in the results and skipped
  std::size_t skipped_after_failure = 0;
  std::size_t ran = 0;
  std::size_t solved = 0;
  std::size_t invalid = 0;
  std::size_t redone = 0;            // rows dropped because their files were incomplete
  bool interrupted = false;
};

// Runs every pair not yet in DIR's results, `options.jobs` at a time. Throws SuiteIoError
// (after stopping the other runs) when the suite cannot write its own files.
RunSummary run_suite(const RunOptions& options, const std::atomic<bool>* interrupt);

// One (problem, configuration) pair of the suite.
struct RunRef {
  const Problem* problem;
  const Config* config;
};

// The pairs of `options` not in `store`, in order (problem-major); counts them in `summary`.
std::vector<RunRef> pending_runs(const RunOptions& options, const ResultStore& store,
                                 RunSummary& summary);

// Runs `runs` (the same code for a local suite and a Slurm task): each run's receipt and row
// are written before the next is counted. Rethrows the first error of the suite's own.
void execute_runs(const RunOptions& options, const std::vector<RunRef>& runs, ResultStore& store,
                  RunSummary& summary, const std::atomic<bool>* interrupt);

// DIR/configs.json: the configurations' names and commands, merged with earlier runs'.
void write_configs(const std::filesystem::path& dir, const std::vector<Config>& configs);

// One run; nullopt when `interrupt` stopped it (nothing is recorded then).
std::optional<RunRecord> run_one(const Problem& problem, const Config& config,
                                 const RunOptions& options, const std::atomic<bool>* interrupt);

}  // namespace lookahead::suite
