// The run list of a Slurm submission: everything a task needs to run its slice of the runs
// with the same runner code as a local suite (problems, configurations, limits, programs),
// written as DIR/slurm/submission-N.json before `sbatch` and read back by each array task.
//
// Slicing: the runs are numbered 0..n-1 in the suite's order; task i of a submission with k
// runs per task runs [i*k, min((i+1)*k, n)). Each task writes its records to its own shard,
// DIR/slurm/tasks/N-i/results.jsonl (no two writers share a file, which matters on network
// file systems), and the shards are merged into DIR/results.jsonl and .csv, each run once.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "runner.hpp"

namespace lookahead::suite {

struct RunList {
  int submission = 0;
  RunOptions options;  // out_dir, problems, configs, limits, planner, validator
  // (index into options.problems, index into options.configs), in run order.
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t runs_per_task = 1;

  std::size_t task_count() const;
  // The runs of task `task_index` (empty past the last task).
  std::vector<RunRef> slice(std::size_t task_index) const;
};

// [begin, end) of task `task_index`, for `run_count` runs cut into slices of `runs_per_task`.
std::pair<std::size_t, std::size_t> slice_bounds(std::size_t run_count, std::size_t runs_per_task,
                                                 std::size_t task_index);

// Builds the list of `runs` (pointers into options.problems and options.configs).
RunList make_run_list(int submission, const RunOptions& options, const std::vector<RunRef>& runs,
                      std::size_t runs_per_task);

std::filesystem::path slurm_dir(const std::filesystem::path& out_dir);
std::filesystem::path run_list_path(const std::filesystem::path& out_dir, int submission);
std::filesystem::path task_dir(const std::filesystem::path& out_dir, int submission,
                               std::size_t task_index);

// Written with support::write_output_file; SuiteIoError on failure.
void write_run_list(const RunList& list);
// Throws std::runtime_error naming the file when it is missing or malformed.
RunList load_run_list(const std::filesystem::path& out_dir, int submission);
// The submissions recorded under DIR/slurm, in order.
std::vector<int> submissions(const std::filesystem::path& out_dir);

}  // namespace lookahead::suite
