#include "slurm.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "process.hpp"
#include "report.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

constexpr double kTimeMargin = 1.25;        // factor on the tasks' worst-case time
constexpr long kTaskStartup_s = 60;         // the task's own start and merge
constexpr double kRunOverhead_s = 2.5;      // kill margin and grace past a run's limit
constexpr std::uint64_t kMemoryHeadroom_mb = 256;  // runner and validator beside the run

struct CommandOutput {
  int exit_code = 0;
  std::string out;
  std::string err;
};

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// Runs a Slurm command found on PATH, its output in temporary files.
CommandOutput run_slurm_command(const std::string& program, const std::vector<std::string>& args) {
  auto path = find_in_path(program);
  if (!path) throw SlurmError(program + " not found on PATH (is Slurm's client installed?)");
  char pattern[] = "/tmp/lookahead-suite-slurm-XXXXXX";
  if (::mkdtemp(pattern) == nullptr) throw SlurmError("cannot create a temporary folder");
  const fs::path scratch = pattern;
  ProcessSpec spec;
  spec.argv = {path->string()};
  spec.argv.insert(spec.argv.end(), args.begin(), args.end());
  spec.stdout_path = (scratch / "out").string();
  spec.stderr_path = (scratch / "err").string();
  spec.time_limit_s = 120;
  spec.limit_address_space = false;
  ProcessResult result = run_process(spec);
  CommandOutput output{result.exit_code, read_all(spec.stdout_path), read_all(spec.stderr_path)};
  std::error_code ec;
  fs::remove_all(scratch, ec);
  if (result.termination == Termination::time_limit) {
    throw SlurmError(program + " did not answer within 120 s");
  }
  if (result.termination != Termination::exited) output.exit_code = 128 + result.signal;
  return output;
}

}  // namespace

SlurmRequest slurm_request(double time_limit_s, double validate_time_limit_s,
                           std::uint64_t memory_limit_mb, std::size_t runs_per_task) {
  const double per_run = time_limit_s + kRunOverhead_s + validate_time_limit_s;
  SlurmRequest request;
  request.time_s = static_cast<long>(std::ceil(static_cast<double>(runs_per_task) * per_run *
                                               kTimeMargin)) +
                   kTaskStartup_s;
  request.memory_mb = memory_limit_mb + std::max(kMemoryHeadroom_mb, memory_limit_mb / 10);
  return request;
}

std::string slurm_time_text(long seconds) {
  const long s = std::max(1L, seconds);
  char buffer[64];
  if (s < 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld-%02ld:%02ld:%02ld", s / 86400, (s / 3600) % 24,
                  (s / 60) % 60, s % 60);
  }
  return buffer;
}

std::vector<std::string> sbatch_arguments(const ArrayJob& job, const SlurmOptions& options) {
  std::string array = "--array=0-" + std::to_string(job.task_count == 0 ? 0 : job.task_count - 1);
  if (options.array_limit > 0) array += "%" + std::to_string(options.array_limit);
  std::vector<std::string> args = {"--parsable",
                                   "--job-name=" + job.name,
                                   array,
                                   "--ntasks=1",
                                   "--cpus-per-task=1",
                                   "--time=" + slurm_time_text(job.request.time_s),
                                   "--mem=" + std::to_string(job.request.memory_mb) + "M",
                                   "--output=" + (job.log_dir / "%a.log").string(),
                                   "--chdir=" + job.log_dir.string()};
  if (!options.partition.empty()) args.push_back("--partition=" + options.partition);
  args.insert(args.end(), options.extra.begin(), options.extra.end());
  args.push_back(job.script.string());
  return args;
}

std::string submit_array(const ArrayJob& job, const SlurmOptions& options) {
  CommandOutput output = run_slurm_command("sbatch", sbatch_arguments(job, options));
  if (output.exit_code != 0) {
    throw SlurmError("sbatch failed (exit " + std::to_string(output.exit_code) +
                     "): " + trimmed(output.err + output.out));
  }
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  std::string id = trimmed(output.out);
  id = id.substr(0, id.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw SlurmError("sbatch printed no job id: " + trimmed(output.out + output.err));
  }
  return id;
}

QueueState query_queue(const std::string& job_id) {
  CommandOutput output = run_slurm_command(
      "squeue", {"--noheader", "--array", "--jobs=" + job_id, "--format=%T",
                 "--states=PENDING,RUNNING,CONFIGURING,COMPLETING,SUSPENDED,REQUEUED,RESIZING"});
  QueueState state;
  if (output.exit_code != 0) {
    // A job that has left the controller's memory is "invalid" to squeue: none queued.
    if (output.err.find("Invalid job id") != std::string::npos) return state;
    throw SlurmError("squeue failed (exit " + std::to_string(output.exit_code) +
                     "): " + trimmed(output.err));
  }
  std::istringstream in(output.out);
  std::string line;
  while (std::getline(in, line)) {
    line = trimmed(line);
    if (line.empty()) continue;
    if (line == "PENDING") {
      ++state.pending;
    } else if (line == "RUNNING") {
      ++state.running;
    } else {
      ++state.other;
    }
  }
  return state;
}

std::optional<std::size_t> max_array_size() {
  CommandOutput output = run_slurm_command("scontrol", {"show", "config"});
  if (output.exit_code != 0) return std::nullopt;
  std::istringstream in(output.out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MaxArraySize", 0) != 0) continue;
    auto equals = line.find('=');
    if (equals == std::string::npos) return std::nullopt;
    try {
      return static_cast<std::size_t>(std::stoul(line.substr(equals + 1)));
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

void cancel(const std::string& job_id) {
  CommandOutput output = run_slurm_command("scancel", {job_id});
  if (output.exit_code != 0) {
    throw SlurmError("scancel " + job_id + " failed: " + trimmed(output.err));
  }
}

}  // namespace lookahead::suite
