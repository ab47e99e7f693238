// The Slurm back end of `suite run`: the runs not yet in DIR's results become one run list
// and one `sbatch --array` job whose tasks each call the hidden `suite run-slice` (the same
// runner code as a local suite: limits, validation, receipts and rows); the submitting
// process waits, shows progress from the tasks' result files and `squeue`, and merges the
// tasks' shards into DIR/results.jsonl and .csv. `suite collect DIR` merges later.
//
// Resuming works across back ends: every `suite run` first merges what earlier submissions
// left, then runs (or submits) only what is still missing, and says why each missing run
// of an earlier submission is missing (its task was cancelled, killed, lost with its node,
// or never started).
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "results.hpp"
#include "runner.hpp"
#include "slurm.hpp"

namespace lookahead::suite {

// A run of a submission that is not in the results, and why.
struct MissingRun {
  RunKey key;
  int submission = 0;
  std::string job_id;
  std::size_t task_index = 0;
  std::string reason;
  bool still_queued = false;  // its task is pending or running: not missing yet
};

struct CollectSummary {
  std::size_t merged = 0;             // rows new to DIR/results.jsonl
  std::vector<MissingRun> missing;    // runs of earlier submissions not in the results
  std::vector<std::string> active_jobs;  // jobs with tasks still queued or running
};

// Merges every task's shard into `store` (each run once; rows without a receipt are left
// out) and lists the runs of the submissions that are still missing. `query_slurm` asks
// squeue whether unfinished tasks are still queued (off for tests without a cluster).
CollectSummary collect(const std::filesystem::path& out_dir, ResultStore& store,
                       bool query_slurm = true);

struct SlurmRunSummary {
  RunSummary runs;
  std::string job_id;            // empty when nothing was submitted
  std::size_t submitted = 0;
  std::size_t tasks = 0;
  std::size_t missing_after = 0; // runs of this submission not recorded after it ended
  bool waited = false;
};

SlurmRunSummary run_on_slurm(const RunOptions& options, const SlurmOptions& slurm,
                             const std::filesystem::path& suite_program,
                             const std::atomic<bool>* interrupt);

// The body of one array task: runs slice `task_index` of submission `submission` into its
// shard. Returns the summary (interrupted when Slurm or a user stopped it).
RunSummary run_slice(const std::filesystem::path& out_dir, int submission,
                     std::size_t task_index, const std::atomic<bool>* interrupt);

// "3 runs: line/p01.pddl default (job 12 task 0 was cancelled: ...)" lines for stderr.
std::vector<std::string> describe_missing(const std::vector<MissingRun>& missing,
                                          std::size_t max_lines);

}  // namespace lookahead::suite
