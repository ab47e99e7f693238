// The `suite` program: run benchmark suites (here or on a Slurm cluster), report on them,
// list problems and configurations. `suite COMMAND --help` describes each command.
// Exit codes: 0 done, 1 runtime error (also the suite's own I/O failures), 2 usage error,
// 3 interrupted or incomplete (resume by rerunning the same command).
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "configs.hpp"
#include "lookahead/support/option_values.hpp"
#include "lookahead/support/output_file.hpp"
#include "lookahead/support/version.hpp"
#include "lookahead/support/sanitizers.hpp"
#include "report.hpp"
#include "run_list.hpp"
#include "runner.hpp"
#include "slurm_backend.hpp"
#include "suite_spec.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace lookahead::suite;

namespace {

std::atomic<bool> interrupted{false};

extern "C" void on_signal(int) { interrupted.store(true); }

constexpr int kExitRuntime = 1;
constexpr int kExitUsage = 2;
constexpr int kExitInterrupted = 3;

fs::path own_executable() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() / "suite" : self;
}

void print_usage(std::ostream& out) {
  out << "usage:\n"
         "  suite run (--suite FILE | --domains FOLDER...) --out DIR [options]\n"
         "            [--backend local|slurm] [--partition P] [--array-limit N]\n"
         "            [--slurm-option OPTION...] [--runs-per-task K] [--no-wait]\n"
         "  suite collect DIR        merge the results of Slurm jobs into DIR\n"
         "  suite report DIR [--compare A B] [--size objects|operators|name] ...\n"
         "  suite list (--suite FILE | --domains FOLDER...) [--problems-per-domain N]\n"
         "  suite configs\n"
         "  suite --version\n"
         "`suite COMMAND --help` lists a command's options.\n";
}

// Parses `args` against `desc` (and positional names); prints the help and returns false
// for --help.
bool parse(const std::vector<std::string>& args, po::options_description& desc,
           const po::positional_options_description& positional, po::variables_map& vm,
           const std::string& synopsis) {
  desc.add_options()("help,h", "this help");
  po::store(po::command_line_parser(args).options(desc).positional(positional).run(), vm);
  if (vm.count("help")) {
    std::cout << "usage: " << synopsis << "\n\n" << desc << "\n";
    return false;
  }
  po::notify(vm);
  return true;
}

struct SuiteChoice {
  std::string suite_file;
  std::vector<std::string> domains;
  int per_domain = 0;
};

void add_suite_options(po::options_description& desc, SuiteChoice& choice) {
  desc.add_options()("suite", po::value(&choice.suite_file), "suite file")(
      "domains", po::value(&choice.domains)->multitoken(), "domain folders")(
      "problems-per-domain", po::value(&choice.per_domain), "first N problems of each domain");
}

Suite load_suite(const SuiteChoice& choice) {
  if (choice.suite_file.empty() == choice.domains.empty()) {
    throw po::error("give exactly one of --suite FILE or --domains FOLDER...");
  }
  Suite suite;
  if (!choice.suite_file.empty()) {
    suite = load_suite_file(choice.suite_file);
  } else {
    suite.problems = discover_problems({choice.domains.begin(), choice.domains.end()});
  }
  if (choice.per_domain > 0) suite.problems_per_domain = choice.per_domain;
  if (suite.problems_per_domain) {
    limit_problems_per_domain(suite.problems, *suite.problems_per_domain);
  }
  return suite;
}

int cmd_configs(const std::vector<std::string>& args) {
  po::options_description desc("suite configs");
  po::variables_map vm;
  if (!parse(args, desc, {}, vm, "suite configs  (the named configurations)")) return 0;
  for (const auto& c : builtin_configs()) {
    std::printf("%-20s %s\n", c.name.c_str(), c.command_text().c_str());
  }
  return 0;
}

// `suite list`: the (domain, problem, domain file) triples a run would use, tab-separated.
int cmd_list(const std::vector<std::string>& args) {
  po::options_description desc("suite list");
  SuiteChoice choice;
  add_suite_options(desc, choice);
  po::variables_map vm;
  if (!parse(args, desc, {}, vm,
             "suite list (--suite FILE | --domains FOLDER...) [--problems-per-domain N]\n"
             "  prints domain, problem, domain file, size (from the name) and objects")) {
    return 0;
  }
  for (const auto& p : load_suite(choice).problems) {
    std::cout << p.domain << '\t' << p.name << '\t' << p.domain_file.filename().string() << '\t'
              << (p.size ? std::to_string(*p.size) : "-") << '\t' << p.objects << '\n';
  }
  return 0;
}

struct RunArgs {
  SuiteChoice choice;
  std::vector<std::string> config_names;
  std::string out_dir, planner, validator, backend = "local";
  std::string address_space = "auto";
  std::string time_limit, memory_limit;  // checked in make_run_options
  int jobs = 1;
  SlurmOptions slurm;
};

void add_run_options(po::options_description& desc, RunArgs& a) {
  add_suite_options(desc, a.choice);
  desc.add_options()("configs", po::value(&a.config_names)->multitoken(), "configurations to run")(
      "time-limit", po::value(&a.time_limit),
      "per run: seconds, or 30s, 5m, 2h (default: suite file, else 300)")(
      "memory-limit", po::value(&a.memory_limit),
      "per run: MiB, or 512M, 2G (default: suite file, else 8192)")(
      "jobs", po::value(&a.jobs)->default_value(1), "runs in parallel (local back end)")(
      "out", po::value(&a.out_dir)->required(), "results folder")(
      "planner", po::value(&a.planner), "our planner (default: beside suite)")(
      "validator", po::value(&a.validator), "program run as VALIDATOR validate D P PLAN")(
      "stop-after-failure", "skip larger problems of a domain after a config fails (local)")(
      "no-progress", "no progress bar or progress lines")(
      "address-space-limit", po::value(&a.address_space),
      "on|off: RLIMIT_AS in the child (default on, off in sanitizer builds)")(
      "backend", po::value(&a.backend), "local (default) or slurm")(
      "partition", po::value(&a.slurm.partition), "slurm: partition to submit to")(
      "array-limit", po::value(&a.slurm.array_limit), "slurm: at most N array tasks at once")(
      "slurm-option", po::value(&a.slurm.extra)->multitoken(),
      "slurm: options passed to sbatch as given, e.g. --slurm-option=--account=NAME")(
      "runs-per-task", po::value(&a.slurm.runs_per_task),
      "slurm: runs per array task (default 1, more when the array would be too large)")(
      "no-wait", "slurm: return after submitting; `suite collect DIR` merges later");
}

std::vector<Config> chosen_configs(const Suite& suite, const std::vector<std::string>& names) {
  if (names.empty()) {
    if (suite.configs.empty()) return {*find_builtin_config("default")};
    return suite.configs;
  }
  std::vector<Config> configs;
  for (const auto& name : names) {
    bool found = false;
    for (const auto& c : suite.configs) {
      if (c.name == name) {
        configs.push_back(c);
        found = true;
      }
    }
    if (!found) {
      auto c = find_builtin_config(name);
      if (!c) throw po::error("unknown configuration " + name + " (see `suite configs`)");
      configs.push_back(*c);
    }
  }
  return configs;
}

bool address_space_limit(const std::string& choice) {
  if (choice == "on" || choice == "off") return choice == "on";
  if (choice != "auto") throw po::error("--address-space-limit takes on or off");
#if defined(LOOKAHEAD_ADDRESS_SANITIZER)
  // The sanitizer runtime reserves terabytes of shadow memory: an address-space limit
  // stops the (equally instrumented) planner before main. The RSS watchdog still applies.
  return false;
#else
  return true;
#endif
}

RunOptions make_run_options(const RunArgs& a, const po::variables_map& vm) {
  Suite suite = load_suite(a.choice);
  RunOptions options;
  options.problems = suite.problems;
  options.configs = chosen_configs(suite, a.config_names);
  // The planner's checks (finite, positive, in range): a bad value is a usage error.
  options.time_limit_s = a.time_limit.empty()
                             ? suite.time_limit_s.value_or(300)
                             : lookahead::support::parse_duration_seconds(a.time_limit, "--time-limit");
  options.memory_limit_mb = a.memory_limit.empty() ? suite.memory_limit_mb.value_or(8192)
                                                   : memory_limit_mb(a.memory_limit, "--memory-limit");
  options.validate_time_limit_s = validation_time_limit(options.time_limit_s);
  options.jobs = a.jobs;
  options.out_dir = fs::absolute(a.out_dir);
  options.planner =
      a.planner.empty() ? own_executable().parent_path() / "planner" : fs::absolute(a.planner);
  options.validator = a.validator.empty() ? options.planner : fs::absolute(a.validator);
  options.stop_after_failure = suite.stop_after_failure || vm.count("stop-after-failure");
  options.progress = !vm.count("no-progress");
  options.limit_address_space = address_space_limit(a.address_space);
  if (options.problems.empty()) throw po::error("the suite has no problems");
  bool needs_planner = !vm.count("validator");
  for (const auto& c : options.configs) needs_planner |= c.kind == Config::Kind::planner;
  if (needs_planner && ::access(options.planner.c_str(), X_OK) != 0) {
    std::cerr << "suite: warning: planner not found at " << options.planner
              << " (runs that need it will be errors)\n";
  }
  return options;
}

void print_summary(const RunSummary& summary, const fs::path& out_dir) {
  if (summary.redone) {
    std::cerr << "suite: " << summary.redone
              << " recorded runs had incomplete files and were redone\n";
  }
  std::cerr << "suite: " << summary.ran << " runs done (" << summary.solved << " solved";
  if (summary.invalid) std::cerr << ", " << summary.invalid << " INVALID PLANS";
  std::cerr << "), " << summary.already_done << " already in " << out_dir.string();
  if (summary.skipped_after_failure) {
    std::cerr << ", " << summary.skipped_after_failure << " skipped after a failure";
  }
  std::cerr << "\n";
}

int run_slurm_backend(const RunOptions& options, const SlurmOptions& slurm) {
  if (options.stop_after_failure) {
    throw po::error("stop-after-failure needs the runs of a domain in order: local back end only");
  }
  SlurmRunSummary s = run_on_slurm(options, slurm, own_executable(), &interrupted);
  print_summary(s.runs, options.out_dir);
  if (s.job_id.empty()) return 0;
  if (!slurm.wait) {
    std::cerr << "suite: not waiting; `suite collect " << options.out_dir.string()
              << "` merges the results, `squeue -j " << s.job_id << "` shows the job\n";
    return 0;
  }
  if (s.runs.interrupted) {
    std::cerr << "suite: stopped waiting; job " << s.job_id << " keeps running (scancel "
              << s.job_id << " stops it); `suite collect " << options.out_dir.string()
              << "` merges its results, rerunning the same command resubmits what is missing\n";
    return kExitInterrupted;
  }
  if (s.missing_after > 0) {
    std::cerr << "suite: rerun the same command to submit the missing runs again\n";
    return kExitInterrupted;
  }
  return 0;
}

int cmd_run(const std::vector<std::string>& args) {
  po::options_description desc("suite run");
  RunArgs a;
  add_run_options(desc, a);
  po::variables_map vm;
  if (!parse(args, desc, {}, vm,
             "suite run (--suite FILE | --domains FOLDER...) --out DIR [options]\n"
             "  runs every (problem, configuration) pair not yet in DIR/results.jsonl")) {
    return 0;
  }
  if (a.jobs < 1) throw po::error("--jobs must be at least 1");
  if (a.backend != "local" && a.backend != "slurm") throw po::error("--backend takes local or slurm");
  a.slurm.wait = !vm.count("no-wait");
  RunOptions options = make_run_options(a, vm);
  if (a.backend == "slurm") return run_slurm_backend(options, a.slurm);
  // Runs an earlier Slurm submission left are merged first, so they are not redone.
  std::size_t redone = 0;
  {
    ResultStore store(options.out_dir);
    redone = store.dropped().size();
    CollectSummary merged = collect(options.out_dir, store, false);
    if (merged.merged) std::cerr << "suite: merged " << merged.merged << " runs of Slurm jobs\n";
  }
  RunSummary summary = run_suite(options, &interrupted);
  summary.redone += redone;
  print_summary(summary, options.out_dir);
  if (summary.interrupted) {
    std::cerr << "suite: interrupted; rerun the same command to resume\n";
    return kExitInterrupted;
  }
  return 0;
}

int cmd_collect(const std::vector<std::string>& args) {
  po::options_description desc("suite collect");
  std::string dir;
  desc.add_options()("dir", po::value(&dir)->required(), "results folder");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (!parse(args, desc, positional, vm,
             "suite collect DIR  (merge the results of DIR's Slurm jobs)")) {
    return 0;
  }
  const fs::path out = fs::absolute(dir);
  ResultStore store(out);
  CollectSummary s = collect(out, store);
  std::size_t queued = 0;
  std::vector<MissingRun> lost;
  for (const auto& m : s.missing) {
    if (m.still_queued) {
      ++queued;
    } else {
      lost.push_back(m);
    }
  }
  std::cerr << "suite: merged " << s.merged << " runs; " << store.records().size()
            << " runs in " << (out / "results.jsonl").string() << "; " << queued
            << " still queued or running\n";
  if (!lost.empty()) {
    std::cerr << "suite: " << lost.size() << " runs are missing (`suite run` again resubmits them):\n";
    for (const auto& line : describe_missing(lost, 20)) std::cerr << "suite:   " << line << "\n";
  }
  return queued > 0 || !lost.empty() ? kExitInterrupted : 0;
}

// `suite run-slice DIR --submission N --task-index I`: the body of a Slurm array task.
int cmd_run_slice(const std::vector<std::string>& args) {
  po::options_description desc("suite run-slice");
  std::string dir;
  int submission = 0;
  std::size_t task = 0;
  desc.add_options()("dir", po::value(&dir)->required(), "results folder")(
      "submission", po::value(&submission)->required(), "submission number")(
      "task-index", po::value(&task)->required(), "array task index");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (!parse(args, desc, positional, vm,
             "suite run-slice DIR --submission N --task-index I  (run by Slurm array tasks)")) {
    return 0;
  }
  RunSummary s = run_slice(fs::absolute(dir), submission, task, &interrupted);
  std::cerr << "suite: task " << task << ": " << s.ran << " runs done (" << s.solved
            << " solved), " << s.already_done << " done before\n";
  return s.interrupted ? kExitInterrupted : 0;
}

int cmd_report(const std::vector<std::string>& args) {
  po::options_description desc("suite report");
  std::string dir;
  std::vector<std::string> compare;
  std::string size = "objects";
  ReportOptions options;
  std::string gnuplot;
  std::string reference;
  desc.add_options()("dir", po::value(&dir)->required(), "results folder")(
      "compare", po::value(&compare)->multitoken(),
      "two configurations A B for ratios and scatter plots (default: the first two)")(
      "size", po::value(&size),
      "x axis of the per-domain plots: objects (default), operators (ground operators) or name")(
      "title", po::value(&options.title), "report title")(
      "gnuplot", po::value(&gnuplot), "gnuplot program")("no-plots", "tables only")(
      "reference-costs", po::value(&reference),
      "CSV domain,problem,cost: checks costs, and is the best known cost of the quality score");
  po::positional_options_description positional;
  positional.add("dir", 1);
  po::variables_map vm;
  if (!parse(args, desc, positional, vm,
             "suite report DIR [options]  (writes DIR/report.md and DIR/plots/*.png)")) {
    return 0;
  }
  if (!compare.empty() && compare.size() != 2) throw po::error("--compare takes two names");
  auto axis = parse_size_axis_text(size);
  if (!axis) throw po::error("--size takes objects, operators or name");
  options.size_axis = *axis;
  options.dir = fs::absolute(dir);
  if (compare.size() == 2) {
    options.compare_a = compare[0];
    options.compare_b = compare[1];
  }
  options.gnuplot = gnuplot;
  options.plots = !vm.count("no-plots");
  if (!reference.empty()) options.reference_costs = fs::absolute(reference);
  ReportFiles files = write_report(options);
  std::cout << files.markdown.string() << "\n";
  for (const auto& p : files.plots) std::cout << p.string() << "\n";
  return 0;
}

int dispatch(const std::string& command, const std::vector<std::string>& args) {
  if (command == "configs") return cmd_configs(args);
  if (command == "run") return cmd_run(args);
  if (command == "collect") return cmd_collect(args);
  if (command == "run-slice") return cmd_run_slice(args);
  if (command == "list") return cmd_list(args);
  if (command == "report") return cmd_report(args);
  if (command == "--help" || command == "-h" || command == "help") {
    print_usage(std::cout);
    return 0;
  }
  std::cerr << "suite: unknown command " << command << "\n";
  print_usage(std::cerr);
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);

  if (argc < 2) {
    print_usage(std::cerr);
    return kExitUsage;
  }
  const std::string command = argv[1];
  if (command == "--version") {
    std::cout << lookahead::support::version_line("suite") << "\n";
    return 0;
  }
  try {
    int code = dispatch(command, std::vector<std::string>(argv + 2, argv + argc));
    lookahead::support::finish_stdout();
    return code;
  } catch (const po::error& e) {
    std::cerr << "suite " << command << ": " << e.what() << "\n";
    print_usage(std::cerr);
    return kExitUsage;
  } catch (const lookahead::support::OptionValueError& e) {
    std::cerr << "suite " << command << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const SuiteIoError& e) {
    std::cerr << "suite " << command << ": error: the suite could not write its own files, "
              << "nothing was concluded from it: " << e.what() << "\n";
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "suite " << command << ": error: " << e.what() << "\n";
    return kExitRuntime;
  }
}
