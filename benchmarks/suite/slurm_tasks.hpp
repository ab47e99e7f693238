// The marks an array task leaves in its folder DIR/slurm/tasks/N-I/: started.json (job,
// task, host) when it begins, finished.json (runs done, interrupted) when it ends, and its
// shard results.jsonl between. The collector reads them to tell a run still queued from one
// whose task was cancelled, killed or lost.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace lookahead::suite {

struct TaskMark {
  std::string job_id;
  std::string host;
  std::size_t ran = 0;
  bool interrupted = false;
};

void mark_task_started(const std::filesystem::path& task_dir, const std::string& job_id);
void mark_task_finished(const std::filesystem::path& task_dir, std::size_t ran, bool interrupted);
std::optional<TaskMark> task_started(const std::filesystem::path& task_dir);
std::optional<TaskMark> task_finished(const std::filesystem::path& task_dir);

// DIR/slurm/submission-N.job: the job id sbatch returned.
void write_job_id(const std::filesystem::path& out_dir, int submission, const std::string& id);
std::string read_job_id(const std::filesystem::path& out_dir, int submission);

// The line Slurm writes into a task's log when it ends it ("*** JOB 12 ON vm CANCELLED AT
// ... ***", "... DUE TO TIME LIMIT ***"), or empty.
std::string slurm_end_line(const std::filesystem::path& log);

}  // namespace lookahead::suite
