// Merging the array tasks' shards into the results, and why a submitted run is missing.
#include <fstream>
#include <map>
#include <set>

#include "run_list.hpp"
#include "slurm_backend.hpp"
#include "slurm_tasks.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

fs::path task_log(const fs::path& out_dir, int submission, std::size_t task_index) {
  return slurm_dir(out_dir) / "logs" / std::to_string(submission) /
         (std::to_string(task_index) + ".log");
}

std::string last_log_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last.size() > 200 ? last.substr(0, 200) + "..." : last;
}

// Why a run of task `task_index` is not in the results, given whether its job still has tasks
// in the queue.
MissingRun explain(const fs::path& out_dir, int submission, const std::string& job_id,
                   std::size_t task_index, bool job_active) {
  MissingRun m;
  m.submission = submission;
  m.job_id = job_id;
  m.task_index = task_index;
  const fs::path dir = task_dir(out_dir, submission, task_index);
  const std::string task = "job " + job_id + " task " + std::to_string(task_index);
  auto started = task_started(dir);
  auto finished = task_finished(dir);
  if (!started) {
    m.still_queued = job_active;
    // A task that ran but never reached the runner (its program missing or being rebuilt)
    // left its error in the log; one with no log was cancelled before it ran.
    const std::string last = last_log_line(task_log(out_dir, submission, task_index));
    m.reason = job_active      ? task + " is still queued"
               : last.empty()  ? task + " never started (cancelled before it ran)"
                               : task + " did not start the suite: " + last;
  } else if (!finished) {
    m.still_queued = job_active;
    const std::string end = slurm_end_line(task_log(out_dir, submission, task_index));
    m.reason = job_active ? task + " is running on " + started->host
                          : task + " started on " + started->host + " but did not finish: " +
                                (end.empty() ? "killed by Slurm, cancelled, or its node was lost"
                                             : end);
  } else if (finished->interrupted) {
    // The runner got a signal (scancel, Slurm's time limit, a shutdown) and stopped cleanly.
    const std::string end = slurm_end_line(task_log(out_dir, submission, task_index));
    m.reason = task + " started on " + started->host + " and was stopped before this run ended: " +
               (end.empty() ? "the task was signalled (cancelled or preempted)" : end);
  } else {
    m.reason = task + " finished without a complete record of this run";
  }
  return m;
}

// The shard's rows that the results do not have yet (and whose receipt is there).
void fresh_rows(const fs::path& out_dir, const fs::path& dir, const ResultStore& store,
                std::set<RunKey>& keys, std::vector<RunRecord>& fresh) {
  for (auto& r : load_results(dir)) {
    if (store.contains(key_of(r)) || !has_receipt(out_dir, r)) continue;
    if (keys.insert(key_of(r)).second) fresh.push_back(std::move(r));
  }
}

bool job_is_active(const std::string& job_id, bool query_slurm) {
  if (!query_slurm || job_id.empty()) return false;
  return query_queue(job_id).active() > 0;
}

}  // namespace

CollectSummary collect(const fs::path& out_dir, ResultStore& store, bool query_slurm) {
  CollectSummary summary;
  // The latest submission of each run decides why it is missing.
  std::map<RunKey, MissingRun> latest;
  std::vector<RunList> lists;
  for (int submission : submissions(out_dir)) lists.push_back(load_run_list(out_dir, submission));
  // Every shard's new rows in one append (one write and fsync per results file).
  std::set<RunKey> keys;
  std::vector<RunRecord> fresh;
  for (const auto& list : lists) {
    for (std::size_t t = 0; t < list.task_count(); ++t) {
      fresh_rows(out_dir, task_dir(out_dir, list.submission, t), store, keys, fresh);
    }
  }
  store.append_all(fresh);
  summary.merged = fresh.size();
  for (const auto& list : lists) {
    const int submission = list.submission;
    const std::string job_id = read_job_id(out_dir, submission);
    bool active = job_is_active(job_id, query_slurm);
    if (active) summary.active_jobs.push_back(job_id);
    for (std::size_t t = 0; t < list.task_count(); ++t) {
      for (const RunRef& run : list.slice(t)) {
        RunKey key{run.problem->domain, run.problem->name, run.config->name};
        if (store.contains(key)) {
          latest.erase(key);
          continue;
        }
        MissingRun m = explain(out_dir, submission, job_id, t, active);
        m.key = key;
        latest[key] = m;
      }
    }
  }
  for (auto& [key, m] : latest) summary.missing.push_back(m);
  return summary;
}

std::vector<std::string> describe_missing(const std::vector<MissingRun>& missing,
                                          std::size_t max_lines) {
  // Grouped by reason, so that a cancelled task of 40 runs is one line.
  std::map<std::string, std::vector<const MissingRun*>> by_reason;
  for (const auto& m : missing) by_reason[m.reason].push_back(&m);
  std::vector<std::string> lines;
  for (const auto& [reason, runs] : by_reason) {
    if (lines.size() >= max_lines) {
      lines.push_back("... and more");
      break;
    }
    std::string names;
    for (std::size_t i = 0; i < runs.size() && i < 3; ++i) {
      const auto& [domain, problem, config] = runs[i]->key;
      names += (i ? ", " : "") + domain + "/" + problem + " " + config;
    }
    if (runs.size() > 3) names += ", ...";
    lines.push_back(std::to_string(runs.size()) + (runs.size() == 1 ? " run (" : " runs (") +
                    names + "): " + reason);
  }
  return lines;
}

}  // namespace lookahead::suite
