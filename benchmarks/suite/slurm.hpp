// Slurm's commands as the suite uses them: one `sbatch --array` job per submission, the
// array's tasks counted with `squeue`, the cluster's array size limit from `scontrol`.
// Every command runs as a child process (no shell), with a time limit; a failure throws
// SlurmError carrying the command's own message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lookahead::suite {

class SlurmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SlurmOptions {
  std::string partition;                 // empty: the cluster's default partition
  int array_limit = 0;                   // at most this many tasks at once (0: no limit)
  std::vector<std::string> extra;        // passed to sbatch as given (--account=..., --qos=...)
  std::size_t runs_per_task = 0;         // 0: one run per task, more when the array would
                                         // exceed the cluster's MaxArraySize
  bool wait = true;                      // wait for the job and merge its results
  double poll_interval_s = 2;
};

// What a task asks of Slurm, derived from the per-run limits (which the runner enforces
// itself inside the task): time for `runs_per_task` runs, each at most its time limit, the
// kill grace and the validation, with a margin; memory for one run plus the runner and the
// validator.
struct SlurmRequest {
  long time_s = 0;
  std::uint64_t memory_mb = 0;
};
SlurmRequest slurm_request(double time_limit_s, double validate_time_limit_s,
                           std::uint64_t memory_limit_mb, std::size_t runs_per_task);
// Slurm's time format: minutes:seconds or days-hours:minutes:seconds.
std::string slurm_time_text(long seconds);

struct ArrayJob {
  std::filesystem::path script;   // the batch script
  std::filesystem::path log_dir;  // one log per task
  std::string name;
  std::size_t task_count = 0;
  SlurmRequest request;
};

// sbatch's arguments for `job` (without the program itself).
std::vector<std::string> sbatch_arguments(const ArrayJob& job, const SlurmOptions& options);

// Submits the array job; returns its job id. SlurmError with sbatch's message on failure.
std::string submit_array(const ArrayJob& job, const SlurmOptions& options);

// The tasks of a job that are still in the queue (pending, running, completing, ...).
struct QueueState {
  std::size_t pending = 0;
  std::size_t running = 0;
  std::size_t other = 0;  // completing, suspended, requeued, ...
  std::size_t active() const { return pending + running + other; }
};
QueueState query_queue(const std::string& job_id);

// MaxArraySize of the cluster (`scontrol show config`), nullopt when it cannot be read.
std::optional<std::size_t> max_array_size();

// Cancels a job or one of its array tasks ("12" or "12_3").
void cancel(const std::string& job_id);

}  // namespace lookahead::suite
