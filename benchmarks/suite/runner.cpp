#include "runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <cctype>
#include <sstream>
#include <system_error>
#include <thread>
#include <cerrno>
#include <exception>

#include <nlohmann/json.hpp>

#include "lookahead/support/output_file.hpp"
#include "process.hpp"
#include "progress.hpp"

namespace lookahead::suite {

namespace fs = std::filesystem;

namespace {

constexpr double kKillMargin = 0.5;  // seconds past the time limit before the group is killed

std::string read_text(const fs::path& file, std::size_t max_bytes = 1 << 20) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::string text(max_bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(max_bytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

// The tail of a log, for the note column: the last non-empty line, shortened.
std::string last_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  if (last.size() > 200) last = last.substr(0, 200) + "...";
  return last;
}

std::string first_lines(const std::string& text, int n) {
  std::istringstream in(text);
  std::string line;
  std::string out;
  for (int i = 0; i < n && std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out += (out.empty() ? "" : " | ") + line;
    ++i;
  }
  if (out.size() > 300) out = out.substr(0, 300) + "...";
  return out;
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// Messages with which allocators and runtimes report exhausted memory. (Plain searches, not
// std::regex, whose gcc 12 headers warn under the sanitizers.)
bool mentions_out_of_memory(const std::string& text) {
  static const char* const markers[] = {"bad_alloc",         "memoryerror",      "out of memory",
                                        "cannot allocate memory", "memory exhausted",
                                        "failed to allocate", "std::length_error"};
  const std::string lower = lowercase(text);
  for (const char* m : markers) {
    if (lower.find(m) != std::string::npos) return true;
  }
  return false;
}

// The line that reports exhausted memory (for the note).
std::string out_of_memory_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (mentions_out_of_memory(line)) return line.size() > 200 ? line.substr(0, 200) : line;
  }
  return last_line(text);
}

// An anytime planner writes plan.1, plan.2, ...: the last one is its best.
std::optional<fs::path> find_plan_file(const fs::path& plan) {
  if (fs::is_regular_file(plan)) return plan;
  std::optional<fs::path> best;
  for (int i = 1; fs::is_regular_file(plan.string() + "." + std::to_string(i)); ++i) {
    best = plan.string() + "." + std::to_string(i);
  }
  return best;
}

// The last of an anytime planner's numbered plans (plan.1, plan.2, ...) that was written by
// `deadline`: as in the IPC, the plans of a run that the time limit ends still count.
std::optional<fs::path> plan_written_by(const fs::path& plan, fs::file_time_type deadline) {
  std::optional<fs::path> best;
  for (int i = 1;; ++i) {
    const fs::path numbered = plan.string() + "." + std::to_string(i);
    std::error_code ec;
    const auto written = fs::last_write_time(numbered, ec);
    if (ec || !fs::is_regular_file(numbered, ec)) return best;
    if (written <= deadline) best = numbered;
  }
}

struct PlanSummary {
  long length = 0;
  std::optional<double> cost;
};

PlanSummary summarize_plan(const fs::path& plan) {
  PlanSummary s;
  std::ifstream in(plan);
  std::string line;
  while (std::getline(in, line)) {
    auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos) continue;
    if (line[start] == '(') {
      ++s.length;
      continue;
    }
    // "; cost = N (unit cost)" as our planner and Fast Downward write it.
    if (line[start] != ';') continue;
    auto key = line.find("cost", start);
    if (key == std::string::npos) continue;
    auto equals = line.find_first_not_of(" \t", key + 4);
    if (equals == std::string::npos || line[equals] != '=') continue;
    try {
      s.cost = std::stod(line.substr(equals + 1));
    } catch (const std::exception&) {
    }
  }
  return s;
}

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", s);
  return buffer;
}

// Reads our planner's --stats-json into the record; silent when the file is missing (a run
// killed before it wrote it).
void read_stats(const fs::path& stats, RunRecord& r) {
  if (!fs::is_regular_file(stats)) return;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(stats));
  } catch (const std::exception& e) {
    r.note += (r.note.empty() ? "" : "; ") + std::string("unreadable stats json: ") + e.what();
    return;
  }
  auto number = [&j](const nlohmann::json& obj, const char* key) -> std::optional<double> {
    auto it = obj.find(key);
    if (it == obj.end() || !it->is_number()) return std::nullopt;
    return it->get<double>();
  };
  auto integer = [&](const char* key) -> std::optional<long> {
    auto v = number(j, key);
    if (!v) return std::nullopt;
    return static_cast<long>(*v);
  };
  r.ground_operators = integer("operators");
  r.expansions = integer("expanded");
  r.generations = integer("generated");
  r.evaluations = integer("evaluated");
  if (auto v = integer("plan_length")) r.plan_length = v;
  if (auto v = number(j, "plan_cost")) r.cost = v;
  if (auto v = number(j, "peak_memory_kb")) r.peak_memory_kb = static_cast<std::uint64_t>(*v);
  auto time = j.find("time");
  if (time != j.end() && time->is_object()) {
    r.parse_time = number(*time, "parse");
    r.ground_time = number(*time, "ground");
    r.search_time = number(*time, "search");
    if (auto total = number(*time, "total")) r.total_time = *total;
  }
}

// Planner exit codes that are verdicts (Fast Downward's ranges), in one table. Codes not
// listed are errors, or memouts when the output says the memory ran out.
struct ExitCodeVerdict {
  int first;
  int last;
  RunStatus status;
  const char* note;  // empty: none
};
constexpr ExitCodeVerdict kExitCodeVerdicts[] = {
    {10, 11, RunStatus::unsolvable, ""},
    {12, 12, RunStatus::unsolvable, "search space exhausted by an incomplete search"},
    {13, 19, RunStatus::unsolvable, ""},
    {20, 20, RunStatus::memout, "planner reported out of memory"},
    {21, 21, RunStatus::timeout, "planner reported out of time"},
    {22, 22, RunStatus::memout, "planner reported out of memory"},
    {23, 23, RunStatus::timeout, "planner reported out of time"},
    {24, 24, RunStatus::memout, "planner reported out of memory"},
};

void set_status_from_exit(int code, const std::string& err_text, RunRecord& r) {
  for (const auto& v : kExitCodeVerdicts) {
    if (code < v.first || code > v.last) continue;
    r.status = v.status;
    r.note = v.note;
    if (v.status != RunStatus::unsolvable) r.note += " (exit " + std::to_string(code) + ")";
    return;
  }
  if (mentions_out_of_memory(err_text)) {
    r.status = RunStatus::memout;
    r.note = "out of memory: " + out_of_memory_line(err_text);
  } else {
    r.status = RunStatus::error;
    r.note = "exit " + std::to_string(code) + ": " + last_line(err_text);
  }
}

// errno values that mean the suite's own file system failed, not the planner.
bool is_storage_failure(int error) {
  return error == ENOSPC || error == EDQUOT || error == EROFS || error == EIO;
}

// A fresh run folder; its failure is the suite's (SuiteIoError).
void make_run_folder(const fs::path& run_dir) {
  std::error_code ec;
  fs::remove_all(run_dir, ec);  // leftovers of an interrupted attempt
  if (!ec) fs::create_directories(run_dir, ec);
  if (ec) throw SuiteIoError("cannot create " + run_dir.string() + ": " + ec.message());
}

void write_suite_file(const fs::path& file, const std::string& text) {
  try {
    support::write_output_file(file.string(), text);
  } catch (const support::OutputFileError& e) {
    throw SuiteIoError(e.what());
  }
}

// The planner's command: our planner with the files, limits and statistics file, or an
// external template through /bin/sh.
ProcessSpec planner_spec(const Problem& problem, const Config& config, const RunOptions& options,
                         const fs::path& run_dir) {
  const fs::path plan = run_dir / "plan";
  ProcessSpec spec;
  spec.stdout_path = (run_dir / "stdout.log").string();
  spec.stderr_path = (run_dir / "stderr.log").string();
  spec.working_dir = run_dir.string();
  // Our planner stops itself at the limit (exit 23, with its statistics): the hard kill
  // comes a moment later. A run that ends past the limit counts as a timeout either way.
  spec.time_limit_s = options.time_limit_s + kKillMargin;
  spec.memory_limit_bytes = options.memory_limit_mb * 1024ULL * 1024ULL;
  spec.limit_address_space = options.limit_address_space;
  if (config.kind == Config::Kind::planner) {
    spec.argv = {options.planner.string(), "solve", problem.domain_file.string(),
                 problem.problem_file.string()};
    spec.argv.insert(spec.argv.end(), config.planner_args.begin(), config.planner_args.end());
    for (const std::string& a :
         {std::string("--plan-file"), plan.string(), std::string("--time-limit"),
          seconds_text(options.time_limit_s), std::string("--memory-limit"),
          std::to_string(options.memory_limit_mb), std::string("--stats-json"),
          (run_dir / "stats.json").string(), std::string("--quiet")}) {
      spec.argv.push_back(a);
    }
  } else {
    std::string command = expand_template(
        config.command_template, {{"domain", problem.domain_file.string()},
                                  {"problem", problem.problem_file.string()},
                                  {"plan", plan.string()},
                                  {"time_limit", seconds_text(options.time_limit_s)},
                                  {"memory_limit", std::to_string(options.memory_limit_mb)},
                                  {"planner", options.planner.string()}});
    spec.argv = {"/bin/sh", "-c", command};
  }
  return spec;
}

// The status of a run that did not exit 0 by itself; true when it did (a plan to check).
bool classify(const ProcessResult& process, const std::string& err_text,
              const RunOptions& options, RunRecord& r) {
  switch (process.termination) {
    case Termination::time_limit:
      r.status = RunStatus::timeout;
      if (process.signal != 0) {
        r.note = "killed past the time limit of " + seconds_text(options.time_limit_s) + " s";
      } else if (process.exit_code == 23 || process.exit_code == 21) {
        r.note = "planner reported out of time (exit " + std::to_string(process.exit_code) + ")";
      } else {
        r.note = "ended after the time limit of " + seconds_text(options.time_limit_s) + " s";
      }
      return false;
    case Termination::memory_limit:
      r.status = RunStatus::memout;
      r.note =
          "killed past the memory limit of " + std::to_string(options.memory_limit_mb) + " MB";
      return false;
    case Termination::signaled:
      if (mentions_out_of_memory(err_text)) {
        r.status = RunStatus::memout;
        r.note = "out of memory: " + out_of_memory_line(err_text);
      } else {
        r.status = RunStatus::error;
        r.note = "killed by signal " + std::to_string(process.signal) + ": " + last_line(err_text);
      }
      return false;
    case Termination::exited:
      if (process.exit_code == 0) return true;
      set_status_from_exit(process.exit_code, err_text, r);
      return false;
    case Termination::interrupted:
      return false;
  }
  return false;
}

// Runs the validator on the plan of a run that exited 0 (or on `plan_file`, an anytime
// plan written within the limit); nullopt when interrupted.
std::optional<RunRecord> check_plan(const Problem& problem, const RunOptions& options,
                                    const fs::path& run_dir, RunRecord r,
                                    const std::atomic<bool>* interrupt,
                                    std::optional<fs::path> plan_file = std::nullopt) {
  if (!plan_file) plan_file = find_plan_file(run_dir / "plan");
  if (!plan_file) {
    r.status = RunStatus::error;
    r.note = "exit 0 but no plan file was written";
    return r;
  }
  std::error_code ec;
  if (fs::file_size(*plan_file, ec) == 0 && !ec) {
    r.status = RunStatus::error;
    r.note = "exit 0 but the plan file is empty";
    return r;
  }
  PlanSummary summary = summarize_plan(*plan_file);
  if (!r.plan_length) r.plan_length = summary.length;
  if (!r.cost) r.cost = summary.cost ? *summary.cost : static_cast<double>(summary.length);

  ProcessSpec check;
  check.argv = {options.validator.string(), "validate", problem.domain_file.string(),
                problem.problem_file.string(), plan_file->string()};
  check.stdout_path = (run_dir / "validate.log").string();
  check.stderr_path = (run_dir / "validate.err").string();
  check.time_limit_s = options.validate_time_limit_s;
  ProcessResult validation;
  try {
    validation = run_process(check, interrupt);
  } catch (const std::system_error& e) {
    if (is_storage_failure(e.code().value())) throw SuiteIoError(e.what());
    r.status = RunStatus::error;
    r.note = std::string("plan could not be validated: ") + e.what();
    return r;
  }
  if (validation.termination == Termination::interrupted ||
      (interrupt != nullptr && interrupt->load())) {
    return std::nullopt;
  }
  if (validation.termination == Termination::exited && validation.exit_code == 0) {
    r.status = RunStatus::solved;
    return r;
  }
  const std::string why =
      first_lines(read_text(check.stdout_path) + "\n" + read_text(check.stderr_path), 3);
  if (validation.termination != Termination::exited) {
    // The validator itself failed (crash, timeout): not the planner's fault.
    r.status = RunStatus::error;
    r.note = "validator failed (exit " + std::to_string(validation.exit_code) + "): " + why;
    return r;
  }
  r.status = RunStatus::invalid;
  r.note = "INVALID PLAN: " + why;
  return r;
}

// Whether the runner itself is being stopped. A planner ended by SIGTERM, SIGINT or SIGKILL
// that the runner did not send (or a shell reporting one as 128+N) may have been hit by a
// signal to the whole job first: the runner's own signal is then waited for a moment.
bool stopped_with_the_runner(const ProcessResult& process, const std::atomic<bool>* interrupt) {
  if (interrupt == nullptr) return false;
  if (interrupt->load()) return true;
  const int code = process.termination == Termination::signaled ? 128 + process.signal
                   : process.termination == Termination::exited ? process.exit_code
                                                                 : 0;
  if (code != 128 + SIGTERM && code != 128 + SIGINT && code != 128 + SIGKILL) return false;
  for (int i = 0; i < 40 && !interrupt->load(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return interrupt->load();
}

RunRecord blank_record(const Problem& problem, const Config& config, const RunOptions& options) {
  RunRecord r;
  r.domain = problem.domain;
  r.problem = problem.name;
  r.config = config.name;
  r.size = problem.size;
  r.objects = problem.objects;
  r.time_limit = options.time_limit_s;
  r.memory_limit_mb = options.memory_limit_mb;
  return r;
}

}  // namespace

std::optional<RunRecord> run_one(const Problem& problem, const Config& config,
                                 const RunOptions& options, const std::atomic<bool>* interrupt) {
  RunRecord r = blank_record(problem, config, options);
  const fs::path run_dir = run_folder(options.out_dir, problem.domain, config.name, problem.name);
  make_run_folder(run_dir);
  ProcessSpec spec = planner_spec(problem, config, options, run_dir);
  std::string command_line;
  for (const auto& a : spec.argv) command_line += shell_quote(a) + ' ';
  write_suite_file(run_dir / "command", command_line + "\n");

  ProcessResult process;
  const auto deadline =
      fs::file_time_type::clock::now() + std::chrono::duration_cast<fs::file_time_type::duration>(
                                             std::chrono::duration<double>(options.time_limit_s));
  try {
    process = run_process(spec, interrupt);
  } catch (const std::system_error& e) {
    if (is_storage_failure(e.code().value())) throw SuiteIoError(e.what());
    r.status = RunStatus::error;
    r.exit_code = -1;
    r.note = e.what();
    return r;
  }
  // A signal to the whole job (Slurm's scancel, a lost node's kill) reaches the planner
  // directly too, sometimes before the runner: whatever the planner then did is no verdict.
  const bool runner_stopped = stopped_with_the_runner(process, interrupt);
  if (process.termination == Termination::interrupted || runner_stopped) return std::nullopt;
  if (process.termination == Termination::exited && process.wall_time_s > options.time_limit_s) {
    process.termination = Termination::time_limit;
  }
  r.exit_code = process.exit_code;
  r.wall_time = process.wall_time_s;
  r.total_time = process.wall_time_s;
  if (process.peak_rss_kb > 0) r.peak_memory_kb = process.peak_rss_kb;
  if (config.kind == Config::Kind::planner) read_stats(run_dir / "stats.json", r);
  const std::string err_text = read_text(spec.stderr_path) + "\n" + read_text(spec.stdout_path);
  if (!classify(process, err_text, options, r)) {
    // Plan lengths belong to solved (or invalid) runs only: here, an anytime plan's.
    r.plan_length.reset();
    r.cost.reset();
    const auto anytime =
        r.status == RunStatus::timeout ? plan_written_by(run_dir / "plan", deadline) : std::nullopt;
    if (!anytime) return r;
    r.note = "its last plan written within the time limit (" + r.note + ")";
    return check_plan(problem, options, run_dir, std::move(r), interrupt, anytime);
  }
  return check_plan(problem, options, run_dir, std::move(r), interrupt);
}

// Records the configurations' names and commands in DIR/configs.json (merged with those of
// earlier runs), so that the report keeps the suite's order and can show the commands.
void write_configs(const fs::path& dir, const std::vector<Config>& configs) {
  nlohmann::json list = nlohmann::json::array();
  {
    std::ifstream in(dir / "configs.json");
    if (in) {
      try {
        list = nlohmann::json::parse(in);
      } catch (const std::exception&) {
        list = nlohmann::json::array();
      }
    }
  }
  if (!list.is_array()) list = nlohmann::json::array();
  for (const auto& c : configs) {
    bool known = false;
    for (auto& entry : list) {
      if (entry.value("name", "") == c.name) {
        entry["command"] = c.command_text();
        known = true;
      }
    }
    if (!known) list.push_back({{"name", c.name}, {"command", c.command_text()}});
  }
  write_suite_file(dir / "configs.json", list.dump(2) + "\n");
}

std::vector<RunRef> pending_runs(const RunOptions& options, const ResultStore& store,
                                 RunSummary& summary) {
  std::vector<RunRef> runs;
  for (const auto& p : options.problems) {
    for (const auto& c : options.configs) {
      ++summary.planned;
      if (store.contains({p.domain, p.name, c.name})) {
        ++summary.already_done;
        continue;
      }
      runs.push_back({&p, &c});
    }
  }
  return runs;
}

namespace {

// The shared state of the worker threads: the next run to hand out, stop-after-failure, the
// counts, and the first failure of the suite's own (which stops every worker).
class Dispatcher {
 public:
  Dispatcher(const RunOptions& options, const std::vector<RunRef>& runs, ResultStore& store,
             RunSummary& summary, const std::atomic<bool>* interrupt)
      : options_(options), runs_(runs), store_(store), summary_(summary), interrupt_(interrupt),
        progress_(runs.size(), options.progress) {
    for (const auto& r : store.records()) note_failure(r);
  }

  void work() {
    while (auto run = next()) {
      try {
        std::optional<RunRecord> record = run_one(*run->problem, *run->config, options_, interrupt_);
        if (!record) return;  // interrupted: not recorded, redone on resume
        write_receipt(options_.out_dir, *record);
        store_.append(*record);
        finished(*record);
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
        return;
      }
    }
  }

  void finish() {
    progress_.finish();
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  bool stopping() const {
    return failure_ != nullptr || (interrupt_ != nullptr && interrupt_->load());
  }

  std::optional<RunRef> next() {
    std::lock_guard lock(mutex_);
    while (next_ < runs_.size() && !stopping()) {
      RunRef run = runs_[next_++];
      if (options_.stop_after_failure) {
        auto it = first_failure_.find({run.problem->domain, run.config->name});
        if (it != first_failure_.end() && run.problem->order > it->second) {
          ++summary_.skipped_after_failure;
          progress_.skip();
          continue;
        }
      }
      return run;
    }
    return std::nullopt;
  }

  // The first failing problem (by order) of each (domain, config), for stop-after-failure.
  void note_failure(const RunRecord& r) {
    if (r.status == RunStatus::solved) return;
    for (const auto& p : options_.problems) {
      if (p.domain != r.domain || p.name != r.problem) continue;
      auto key = std::make_pair(r.domain, r.config);
      auto it = first_failure_.find(key);
      if (it == first_failure_.end() || p.order < it->second) first_failure_[key] = p.order;
    }
  }

  void finished(const RunRecord& record) {
    std::lock_guard lock(mutex_);
    ++summary_.ran;
    if (record.status == RunStatus::solved) ++summary_.solved;
    if (record.status == RunStatus::invalid) {
      ++summary_.invalid;
      progress_.message("suite: " + record.note + " (config " + record.config + ", " +
                        record.domain + "/" + record.problem + ")");
    }
    note_failure(record);
    progress_.done(record.status == RunStatus::solved);
  }

  const RunOptions& options_;
  const std::vector<RunRef>& runs_;
  ResultStore& store_;
  RunSummary& summary_;
  const std::atomic<bool>* interrupt_;
  Progress progress_;
  std::mutex mutex_;
  std::size_t next_ = 0;
  std::map<std::pair<std::string, std::string>, std::size_t> first_failure_;
  std::exception_ptr failure_;
};

}  // namespace

void execute_runs(const RunOptions& options, const std::vector<RunRef>& runs, ResultStore& store,
                  RunSummary& summary, const std::atomic<bool>* interrupt) {
  Dispatcher dispatcher(options, runs, store, summary, interrupt);
  const int thread_count = std::max(1, std::min<int>(options.jobs, static_cast<int>(runs.size())));
  std::vector<std::thread> threads;
  for (int i = 0; i < thread_count; ++i) threads.emplace_back([&dispatcher] { dispatcher.work(); });
  for (auto& t : threads) t.join();
  dispatcher.finish();
  summary.interrupted = interrupt != nullptr && interrupt->load();
}

RunSummary run_suite(const RunOptions& options, const std::atomic<bool>* interrupt) {
  ResultStore store(options.out_dir);
  RunSummary summary;
  summary.redone = store.dropped().size();
  write_configs(options.out_dir, options.configs);
  std::vector<RunRef> runs = pending_runs(options, store, summary);
  execute_runs(options, runs, store, summary, interrupt);
  return summary;
}

}  // namespace lookahead::suite
