#include "slurm_backend.hpp"

#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "configs.hpp"
#include "lookahead/support/output_file.hpp"
#include "progress.hpp"
#include "run_list.hpp"
#include "slurm_tasks.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

constexpr int kQueueFailuresTolerated = 15;  // consecutive squeue failures before giving up

void say(const std::string& text) { std::cerr << "suite: " << text << "\n"; }

std::size_t choose_runs_per_task(std::size_t runs, const SlurmOptions& slurm) {
  if (slurm.runs_per_task > 0) return slurm.runs_per_task;
  // One run per task unless the array would be larger than the cluster allows.
  const std::size_t max_tasks = max_array_size().value_or(1001) - 1;
  return std::max<std::size_t>(1, (runs + max_tasks - 1) / std::max<std::size_t>(1, max_tasks));
}

// The batch script every task of the submission runs.
fs::path write_batch_script(const fs::path& out_dir, int submission, const fs::path& suite) {
  const fs::path script =
      slurm_dir(out_dir) / ("submission-" + std::to_string(submission) + ".sh");
  const std::string text =
      "#!/bin/sh\n"
      "# Written by `suite run --backend slurm`: each array task runs its slice of\n"
      "# submission-" + std::to_string(submission) + ".json with the suite's own runner.\n"
      "exec " + shell_quote(suite.string()) + " run-slice " + shell_quote(out_dir.string()) +
      " --submission " + std::to_string(submission) +
      " --task-index \"$SLURM_ARRAY_TASK_ID\"\n";
  try {
    support::write_output_file(script.string(), text);
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
  ::chmod(script.c_str(), 0755);
  return script;
}

// Rows the tasks of `list` have written so far, and how many of them are solved.
std::pair<std::size_t, std::size_t> count_shards(const RunList& list) {
  std::size_t done = 0;
  std::size_t solved = 0;
  for (std::size_t t = 0; t < list.task_count(); ++t) {
    for (const auto& r : load_results(task_dir(list.options.out_dir, list.submission, t))) {
      ++done;
      if (r.status == RunStatus::solved) ++solved;
    }
  }
  return {done, solved};
}

// Polls the shards and the queue until no task of the job is queued or running. False when
// interrupted (the job keeps running).
bool wait_for_job(const RunList& list, const std::string& job_id, const SlurmOptions& slurm,
                  bool progress_enabled, const std::atomic<bool>* interrupt) {
  Progress progress(list.runs.size(), progress_enabled);
  int failures = 0;
  for (;;) {
    QueueState queue;
    try {
      queue = query_queue(job_id);
      failures = 0;
    } catch (const SlurmError& e) {
      if (++failures > kQueueFailuresTolerated) throw;
      progress.message("suite: " + std::string(e.what()) + " (retrying)");
      queue.other = 1;  // unknown: keep waiting
    }
    auto [done, solved] = count_shards(list);
    progress.update(done, solved,
                    "job " + job_id + ": " + std::to_string(queue.running) + " tasks running, " +
                        std::to_string(queue.pending) + " pending");
    if (queue.active() == 0) break;
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration<double>(slurm.poll_interval_s);
    while (std::chrono::steady_clock::now() < until) {
      if (interrupt != nullptr && interrupt->load()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  progress.finish();
  return true;
}

// Submits `runs` as submission `number`; returns the job id.
std::string submit(const RunList& list, const SlurmOptions& slurm, const fs::path& suite_program) {
  const fs::path out_dir = list.options.out_dir;
  write_run_list(list);
  ArrayJob job;
  job.script = write_batch_script(out_dir, list.submission, suite_program);
  job.log_dir = slurm_dir(out_dir) / "logs" / std::to_string(list.submission);
  std::error_code ec;
  fs::create_directories(job.log_dir, ec);
  if (ec) throw SuiteIoError("cannot create " + job.log_dir.string() + ": " + ec.message());
  job.name = "suite-" + out_dir.filename().string();
  job.task_count = list.task_count();
  job.request = slurm_request(list.options.time_limit_s, list.options.validate_time_limit_s,
                              list.options.memory_limit_mb, list.runs_per_task);
  const std::string id = submit_array(job, slurm);
  write_job_id(out_dir, list.submission, id);
  say("submitted job " + id + ": " + std::to_string(job.task_count) + " array tasks of " +
      std::to_string(list.runs_per_task) + (list.runs_per_task == 1 ? " run" : " runs") +
      " (--time=" + slurm_time_text(job.request.time_s) +
      " --mem=" + std::to_string(job.request.memory_mb) + "M per task)");
  return id;
}

// Merges earlier submissions and says what of them is missing; refuses to submit again while
// one of their jobs is still queued.
void merge_earlier(const fs::path& out_dir, ResultStore& store) {
  CollectSummary earlier = collect(out_dir, store);
  if (earlier.merged > 0) say("merged " + std::to_string(earlier.merged) + " runs of earlier jobs");
  if (!earlier.active_jobs.empty()) {
    std::string jobs;
    for (const auto& j : earlier.active_jobs) jobs += (jobs.empty() ? "" : ", ") + j;
    throw SlurmError("job " + jobs + " of this folder still has tasks queued or running; wait "
                     "for it (or scancel it), then rerun; `suite collect " + out_dir.string() +
                     "` merges what it has");
  }
  if (earlier.missing.empty()) return;
  say(std::to_string(earlier.missing.size()) +
      " runs of earlier jobs are missing and are submitted again:");
  for (const auto& line : describe_missing(earlier.missing, 20)) say("  " + line);
}

}  // namespace

SlurmRunSummary run_on_slurm(const RunOptions& options, const SlurmOptions& slurm,
                             const fs::path& suite_program, const std::atomic<bool>* interrupt) {
  SlurmRunSummary result;
  ResultStore store(options.out_dir);
  result.runs.redone = store.dropped().size();
  merge_earlier(options.out_dir, store);
  write_configs(options.out_dir, options.configs);
  std::vector<RunRef> runs = pending_runs(options, store, result.runs);
  if (runs.empty()) return result;

  const auto numbers = submissions(options.out_dir);
  const int number = numbers.empty() ? 1 : numbers.back() + 1;
  RunList list = make_run_list(number, options, runs, choose_runs_per_task(runs.size(), slurm));
  result.job_id = submit(list, slurm, suite_program);
  result.submitted = runs.size();
  result.tasks = list.task_count();
  if (!slurm.wait) return result;
  if (!wait_for_job(list, result.job_id, slurm, options.progress, interrupt)) {
    result.runs.interrupted = true;
    return result;
  }
  result.waited = true;
  CollectSummary after = collect(options.out_dir, store);
  for (const auto& m : after.missing) {
    if (m.submission == number) ++result.missing_after;
  }
  result.runs.ran = result.submitted - result.missing_after;
  for (const auto& r : store.records()) {
    for (const auto& run : runs) {
      if (r.domain == run.problem->domain && r.problem == run.problem->name &&
          r.config == run.config->name) {
        if (r.status == RunStatus::solved) ++result.runs.solved;
        if (r.status == RunStatus::invalid) ++result.runs.invalid;
      }
    }
  }
  if (result.missing_after > 0) {
    say(std::to_string(result.missing_after) + " runs of job " + result.job_id +
        " were not recorded:");
    for (const auto& line : describe_missing(after.missing, 20)) say("  " + line);
  }
  return result;
}

RunSummary run_slice(const fs::path& out_dir, int submission, std::size_t task_index,
                     const std::atomic<bool>* interrupt) {
  RunList list = load_run_list(out_dir, submission);
  list.options.progress = true;  // lines in the task's log
  const fs::path dir = task_dir(out_dir, submission, task_index);
  const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
  mark_task_started(dir, job != nullptr ? job : read_job_id(out_dir, submission));
  // A requeued task keeps what it finished before.
  ResultStore shard(dir, true, out_dir);
  RunSummary summary;
  std::vector<RunRef> todo;
  for (const RunRef& run : list.slice(task_index)) {
    ++summary.planned;
    if (shard.contains({run.problem->domain, run.problem->name, run.config->name})) {
      ++summary.already_done;
    } else {
      todo.push_back(run);
    }
  }
  execute_runs(list.options, todo, shard, summary, interrupt);
  mark_task_finished(dir, summary.ran, summary.interrupted);
  return summary;
}

}  // namespace lookahead::suite
