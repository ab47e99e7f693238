// The `planner` program: check, solve and validate PDDL tasks. A thin shell over the
// planner library; it maps outcomes to Fast Downward style exit codes, enforces time and
// memory limits (so that even grounding cannot overrun them) and writes statistics.

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <boost/program_options.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "embedded_default.hpp"
#include "lookahead/grammar/parser.hpp"
#include "lookahead/planner/lifted_task.hpp"
#include "lookahead/planner/planner.hpp"
#include "find_domain.hpp"
#include "lookahead/support/option_values.hpp"
#include "lookahead/support/output_file.hpp"
#include "lookahead/support/version.hpp"

namespace po = boost::program_options;
namespace grammar = lookahead::grammar;
namespace planner = lookahead::planner;
namespace support = lookahead::support;

namespace {

// Exit codes: Fast Downward's (driver/returncodes.py) wherever the meaning exists.
enum ExitCode : int {
  kSolved = 0,
  kInvalidPlan = 1,            // validate only
  kUsageError = 2,             // as FD's driver (argparse)
  kUnsolvableByGrounding = 10,  // FD: TRANSLATE_UNSOLVABLE
  kUnsolvable = 11,
  kExhausted = 12,
  kOutOfMemory = 22,
  kOutOfTime = 23,
  kOutOfMemoryAndTime = 24,
  kCriticalError = 30,  // FD: TRANSLATE_CRITICAL_ERROR
  kInputError = 31,     // FD: TRANSLATE_INPUT_ERROR
  kSearchCriticalError = 32,
  kUnsupported = 34,  // FD: SEARCH_UNSUPPORTED
};

// The one table of exit codes, printed by --help (and copied into the README).
struct ExitCodeMeaning {
  int code;
  const char* meaning;
};
constexpr ExitCodeMeaning kExitCodeMeanings[] = {
    {kSolved, "solved / input ok / plan valid"},
    {kInvalidPlan, "plan invalid (validate)"},
    {kUsageError, "bad command line (unknown option, bad option value, wrong file count)"},
    {kUnsolvableByGrounding, "proved unsolvable by grounding (goal unreachable in the relaxation)"},
    {kUnsolvable, "proved unsolvable by an exhaustive search"},
    {kExhausted, "incomplete search exhausted (e.g. enforced hill-climbing gave up)"},
    {kOutOfMemory, "out of memory (--memory-limit)"},
    {kOutOfTime, "out of time (--time-limit)"},
    {kOutOfMemoryAndTime, "out of memory and time (FD's code; a single search reports 22 or 23)"},
    {kCriticalError, "critical error: internal error, or output that could not be written"},
    {kInputError, "input error: syntax, semantic, unreadable file or input over a limit"},
    {kSearchCriticalError, "internal error during the search"},
    {kUnsupported, "construct not supported by the planner (e.g. or, forall, derived)"},
};

std::string exit_code_table() {
  std::string text = "exit codes (Fast Downward's; the finer kind is in the message and in\n"
                     "--stats-json as error_kind):\n";
  for (const auto& [code, meaning] : kExitCodeMeanings) {
    std::string number = std::to_string(code);
    text += std::string(4 - number.size(), ' ') + number + "  " + meaning + "\n";
  }
  return text;
}

const char* kCommands = R"(usage:
  planner check DOMAIN [PROBLEM] [--strict]
  planner solve [[DOMAIN] PROBLEM] [options]   (no files: the embedded fruit-stacking task;
                                                a lone PROBLEM finds its domain as FD does)
  planner validate DOMAIN PROBLEM PLAN [--strict]
  planner --version
)";

std::string usage() { return std::string(kCommands) + "\n" + exit_code_table(); }

using Clock = std::chrono::steady_clock;

// The exit code and statistics status of each kind of input error: the one place where a
// diagnostic's kind becomes an exit code.
struct InputErrorExit {
  grammar::DiagnosticKind kind;
  int code;
  const char* status;
};
constexpr InputErrorExit kInputErrorExits[] = {
    {grammar::DiagnosticKind::Syntax, kInputError, "syntax-error"},
    {grammar::DiagnosticKind::Semantic, kInputError, "semantic-error"},
    {grammar::DiagnosticKind::Unsupported, kUnsupported, "unsupported"},
    {grammar::DiagnosticKind::Unreadable, kInputError, "unreadable"},
    {grammar::DiagnosticKind::Limit, kInputError, "input-limit"},
};

const InputErrorExit& input_error_exit(grammar::DiagnosticKind kind) {
  for (const auto& entry : kInputErrorExits) {
    if (entry.kind == kind) return entry;
  }
  return kInputErrorExits[0];
}

// ---------------------------------------------------------------------------------------
// Statistics, shared between the main thread and the watchdog.

struct Stats {
  std::string status = "error";
  std::string error_kind;  // syntax, semantic, unsupported, unreadable, limit, usage, ...
  int exit_code = kCriticalError;
  std::size_t plan_length = 0;
  planner::Cost plan_cost = 0;
  std::uint64_t expanded = 0, generated = 0, evaluated = 0;
  std::size_t facts = 0, operators = 0;
  double parse = 0, ground = 0, search = 0, total = 0;
};

std::mutex g_stats_mutex;
Stats g_stats;
std::string g_stats_path;
bool g_stats_written = false;
Clock::time_point g_start;

long peak_memory_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// Writes the statistics file once (the first final outcome wins). Caller holds the mutex.
// False (after a message) when the file could not be written.
bool write_stats_locked() {
  if (g_stats_path.empty() || g_stats_written) return true;
  g_stats_written = true;
  g_stats.total = std::chrono::duration<double>(Clock::now() - g_start).count();
  nlohmann::json json = {
      {"status", g_stats.status},
      {"exit_code", g_stats.exit_code},
      {"error_kind", g_stats.error_kind},
      {"plan_length", g_stats.plan_length},
      {"plan_cost", g_stats.plan_cost},
      {"expanded", g_stats.expanded},
      {"generated", g_stats.generated},
      {"evaluated", g_stats.evaluated},
      {"facts", g_stats.facts},
      {"operators", g_stats.operators},
      {"time",
       {{"parse", g_stats.parse},
        {"ground", g_stats.ground},
        {"search", g_stats.search},
        {"total", g_stats.total}}},
      {"peak_memory_kb", peak_memory_kb()},
  };
  try {
    lookahead::support::write_output_file(g_stats_path, json.dump(2) + '\n');
  } catch (const lookahead::support::OutputFileError& error) {
    std::cerr << "planner: cannot write the statistics: " << error.what() << '\n';
    return false;
  }
  return true;
}

// The checked end of standard output: false (after a message) when anything written to it
// was lost (stdout on a full disk or /dev/full).
bool stdout_written() {
  static bool reported = false;
  try {
    lookahead::support::finish_stdout();
    return true;
  } catch (const lookahead::support::OutputFileError& error) {
    if (!reported) std::cerr << "planner: " << error.what() << '\n';
    reported = true;
    return false;
  }
}

int finish(const std::string& status, int code, const std::string& error_kind = "") {
  std::lock_guard lock(g_stats_mutex);
  g_stats.status = status;
  g_stats.error_kind = error_kind;
  g_stats.exit_code = code;
  return write_stats_locked() ? code : kCriticalError;
}

// Ends the process with 23 once the time limit has passed. While the search runs it gives
// the search a grace period to stop by itself (it honours the same limit).
class Watchdog {
 public:
  Watchdog(Clock::time_point deadline, const std::atomic<bool>& searching)
      : thread_([this, deadline, &searching] {
          std::unique_lock lock(mutex_);
          if (cv_.wait_until(lock, deadline, [this] { return done_; })) return;
          if (searching && cv_.wait_for(lock, std::chrono::milliseconds(1000),
                                        [this] { return done_; })) {
            return;
          }
          {
            std::lock_guard stats_lock(g_stats_mutex);
            g_stats.status = "out-of-time";
            g_stats.exit_code = kOutOfTime;
            if (!write_stats_locked()) std::_Exit(kCriticalError);
          }
          std::fputs("planner: time limit reached\n", stderr);
          std::fflush(stdout);
          std::_Exit(kOutOfTime);
        }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

// ---------------------------------------------------------------------------------------

// --memory-limit: a size with units, refused when the machine does not have that much.
std::uint64_t memory_limit_bytes(const std::string& text) {
  const std::uint64_t bytes = support::parse_memory_bytes(text, "--memory-limit");
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page_size > 0) {
    const std::uint64_t physical = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
    if (bytes > physical) {
      throw support::OptionValueError("--memory-limit: '" + text + "' is more than this machine's " +
                                      std::to_string(physical >> 20) + " MiB of memory");
    }
  }
  return bytes;
}

// Parses a subcommand's arguments: its `options` plus positional files. Prints the usage and
// returns nothing for --help.
std::optional<po::variables_map> parse_arguments(const std::vector<std::string>& arguments,
                                                 const po::options_description& options) {
  po::options_description hidden;
  hidden.add_options()("files", po::value<std::vector<std::string>>(), "");
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("files", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(arguments).options(all).positional(positional).run(), vm);
  if (vm.count("help")) {
    std::cout << usage() << '\n' << options;
    return std::nullopt;
  }
  return vm;
}

std::vector<std::string> positional_files(const po::variables_map& vm) {
  return vm.count("files") ? vm["files"].as<std::vector<std::string>>() : std::vector<std::string>{};
}

int run_check(const std::vector<std::string>& arguments) {
  po::options_description options("check options");
  options.add_options()("strict", "undeclared requirements are errors")("help,h", "this help");
  const auto parsed = parse_arguments(arguments, options);
  if (!parsed) return kSolved;  // --help
  const po::variables_map& vm = *parsed;
  const auto files = positional_files(vm);
  if (files.empty() || files.size() > 2) {
    std::cerr << "planner check: expected DOMAIN [PROBLEM]\n" << usage();
    return kUsageError;
  }
  grammar::ParseOptions parse_options;
  parse_options.strict = vm.count("strict") > 0;
  const planner::PlanningProblem loaded = files.size() == 2
                                              ? planner::load_files(files[0], files[1], parse_options)
                                              : planner::load_domain_file(files[0], parse_options);
  try {
    planner::translate(loaded.domain, loaded.problem);  // what solve refuses, check refuses
  } catch (const grammar::ParseError& error) {
    throw planner::LoadError(error, loaded.sources);
  }
  const auto& domain = loaded.domain;
  std::ostringstream summary;
  summary << "ok: domain " << domain.name << " (" << domain.types.size() << " types, "
          << domain.constants.size() << " constants, " << domain.predicates.size()
          << " predicates, " << domain.actions.size() << " actions)";
  if (files.size() == 2) {
    const auto& problem = loaded.problem;
    std::size_t atoms = 0;
    for (const auto& element : problem.init) {
      if (element.kind == grammar::ast::InitElement::Kind::Atom) ++atoms;
    }
    summary << ", problem " << problem.name << " (" << problem.objects.size() << " objects, "
            << atoms << " init atoms)";
  }
  std::cerr << loaded.sources.render(loaded.warnings);
  std::cout << summary.str() << '\n';
  return kSolved;
}

int run_validate(const std::vector<std::string>& arguments) {
  po::options_description options("validate options");
  options.add_options()("strict", "undeclared requirements are errors")("help,h", "this help");
  const auto parsed = parse_arguments(arguments, options);
  if (!parsed) return kSolved;  // --help
  const po::variables_map& vm = *parsed;
  const auto files = positional_files(vm);
  if (files.size() != 3) {
    std::cerr << "planner validate: expected DOMAIN PROBLEM PLAN\n" << usage();
    return kUsageError;
  }
  grammar::ParseOptions parse_options;
  parse_options.strict = vm.count("strict") > 0;
  const auto problem = planner::load_files(files[0], files[1], parse_options);
  std::cerr << problem.sources.render(problem.warnings);
  const std::vector<planner::PlanStep> steps = planner::load_plan_file(files[2]);
  const auto result = planner::validate(problem, steps);
  if (!result.valid) {
    std::cout << "invalid plan: " << result.message << '\n';
    return kInvalidPlan;
  }
  std::cout << "valid plan: " << steps.size() << " steps, cost " << result.cost << '\n';
  return kSolved;
}

int run_solve(const std::vector<std::string>& arguments) {
  po::options_description options("solve options");
  options.add_options()
      ("search", po::value<std::string>(), "bfs | astar | gbf | lazy-gbf | wastar | ehc (default lazy-gbf)")
      ("heuristic", po::value<std::string>(), "blind | goalcount | hmax | hadd | ff | lmcut (default ff)")
      ("weight", po::value<std::string>()->default_value("2"), "weight of weighted A* (1 to 1e6)")
      ("preferred", "use preferred operators (FF's helpful actions); on by default for the default search")
      ("exploration", po::value<std::string>(), "lazy-gbf only: type (default; also alternate with a type-based (h, g) open list) | none")
      ("seed", po::value<std::string>()->default_value("1"), "seed of the random choices of type-based exploration (0 to 2^32-1)")
      ("optimal", "optimal plans: A* with LM-cut (unless --search/--heuristic say otherwise)")
      ("plan-file", po::value<std::string>()->default_value("sas_plan"), "write the plan to this file as well as to stdout ('-': stdout only)")
      ("time-limit", po::value<std::string>(), "for the whole run: 30, 30s, 5m, 1h (no unit: seconds); exit 23 when reached")
      ("memory-limit", po::value<std::string>(), "address-space limit: 512M, 2G (no unit: MiB), at most the machine's memory; exit 22 when reached")
      ("stats-json", po::value<std::string>(), "write statistics as one JSON object to this file")
      ("strict", "undeclared requirements are errors")
      ("quiet,q", "no progress output on stderr")
      ("help,h", "this help");
  const auto parsed = parse_arguments(arguments, options);
  if (!parsed) return kSolved;  // --help
  const po::variables_map& vm = *parsed;
  if (vm.count("stats-json")) {
    std::lock_guard lock(g_stats_mutex);
    g_stats_path = vm["stats-json"].as<std::string>();
  }
  auto files = positional_files(vm);
  if (files.size() > 2) {
    std::cerr << "planner solve: expected [DOMAIN] PROBLEM (or nothing for the embedded task)\n";
    return finish("usage-error", kUsageError, "usage");
  }
  if (files.size() == 1) {
    const auto domain = lookahead::planner_cli::find_domain_file(files[0]);
    if (!domain) {
      std::cerr << "planner solve: no domain file for " << files[0]
                << " by Fast Downward's naming rules (tried";
      for (const auto& candidate : lookahead::planner_cli::domain_candidates(files[0])) {
        std::cerr << ' ' << candidate;
      }
      std::cerr << "); give DOMAIN PROBLEM\n";
      return finish("usage-error", kUsageError, "usage");
    }
    files.insert(files.begin(), *domain);
  }
  const bool quiet = vm.count("quiet") > 0;
  const bool optimal = vm.count("optimal") > 0;
  planner::SolveOptions solve_options;
  auto& search = solve_options.search;
  search.algorithm = optimal ? planner::SearchAlgorithm::AStar : planner::SearchAlgorithm::LazyGreedy;
  search.heuristic = optimal ? planner::HeuristicKind::LmCut : planner::HeuristicKind::FF;
  if (vm.count("search")) {
    const auto algorithm = planner::parse_search_algorithm(vm["search"].as<std::string>());
    if (!algorithm) {
      std::cerr << "planner solve: unknown search '" << vm["search"].as<std::string>() << "'\n";
      return finish("usage-error", kUsageError, "usage");
    }
    search.algorithm = *algorithm;
    // A* is for optimal plans: without --heuristic it takes an admissible one.
    if (*algorithm == planner::SearchAlgorithm::AStar) search.heuristic = planner::HeuristicKind::LmCut;
  }
  if (vm.count("heuristic")) {
    const auto heuristic = planner::parse_heuristic(vm["heuristic"].as<std::string>());
    if (!heuristic) {
      std::cerr << "planner solve: unknown heuristic '" << vm["heuristic"].as<std::string>()
                << "'\n";
      return finish("usage-error", kUsageError, "usage");
    }
    search.heuristic = *heuristic;
  }
  search.weight = support::parse_finite(vm["weight"].as<std::string>(), "--weight", 1.0, 1e6);
  const bool default_configuration = !optimal && !vm.count("search") && !vm.count("heuristic");
  search.preferred_operators = vm.count("preferred") > 0 || default_configuration;
  if (vm.count("exploration")) {
    const std::string exploration = vm["exploration"].as<std::string>();
    if (exploration != "type" && exploration != "none") {
      std::cerr << "planner solve: unknown exploration '" << exploration << "' (type | none)\n";
      return finish("usage-error", kUsageError, "usage");
    }
    search.type_exploration = exploration == "type";
  }
  search.random_seed = static_cast<std::uint32_t>(
      support::parse_integer(vm["seed"].as<std::string>(), "--seed", 0, UINT32_MAX));

  std::atomic<bool> searching{false};
  std::optional<Watchdog> watchdog;
  if (vm.count("time-limit")) {
    const double limit = support::parse_duration_seconds(vm["time-limit"].as<std::string>(),
                                                          "--time-limit");
    search.time_limit = std::chrono::duration<double>(limit);
    watchdog.emplace(g_start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(limit)),
                     searching);
  }
  if (vm.count("memory-limit")) {
    const std::uint64_t bytes = memory_limit_bytes(vm["memory-limit"].as<std::string>());
    search.memory_limit_mb = bytes >> 20;
#if !defined(__SANITIZE_ADDRESS__)
    // The sanitizers reserve terabytes of address space: under them only the search's own
    // accounting (memory_limit_mb) applies.
    rlimit limit{};
    limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(bytes);
    if (setrlimit(RLIMIT_AS, &limit) != 0) std::perror("planner: setrlimit");
#endif
  }

  const grammar::ParseOptions parse_options{vm.count("strict") > 0};
  const auto problem =
      files.empty() ? planner::load_strings(std::string(lookahead::embedded::kDomain),
                                            std::string(lookahead::embedded::kProblem), parse_options,
                                            lookahead::embedded::kDomainLabel,
                                            lookahead::embedded::kProblemLabel)
                    : planner::load_files(files[0], files[1], parse_options);
  std::cerr << problem.sources.render(problem.warnings);
  {
    std::lock_guard lock(g_stats_mutex);
    g_stats.parse = problem.parse_seconds;
  }
  if (!quiet) {
    std::cerr << "parsed in " << problem.parse_seconds << " s\nsearch: "
              << planner::to_string(search.algorithm) << " + " << planner::to_string(search.heuristic)
              << (search.preferred_operators ? " with preferred operators\n" : "\n");
  }

  planner::GroundingStatistics grounding;
  planner::GroundTask task;
  try {
    task = planner::ground(problem, &grounding);
  } catch (const grammar::ParseError& error) {
    throw planner::LoadError(error, problem.sources);
  }
  {
    std::lock_guard lock(g_stats_mutex);
    g_stats.ground = grounding.translate_seconds + grounding.ground_seconds;
    g_stats.facts = task.num_facts();
    g_stats.operators = task.operators.size();
  }
  if (!quiet) {
    std::cerr << "grounded: " << task.num_facts() << " facts, " << task.operators.size()
              << " operators, " << task.mutex_groups.size() << " mutex groups in "
              << grounding.translate_seconds + grounding.ground_seconds << " s\n";
  }
  if (!grounding.goal_relaxed_reachable) {
    std::cerr << "no plan: the goal is unreachable even in the delete relaxation\n";
    return finish(planner::to_string(planner::SearchStatus::Unsolvable), kUnsolvableByGrounding);
  }

  planner::SearchObserver observer;
  if (!quiet) {
    observer.on_new_best_h = [](planner::Cost h, std::uint64_t expanded) {
      std::cerr << "new best h = " << h << " after " << expanded << " expansions\n";
    };
    observer.on_new_f_layer = [](planner::Cost f, std::uint64_t expanded) {
      std::cerr << "f = " << f << " after " << expanded << " expansions\n";
    };
    observer.on_progress = [](std::uint64_t expanded, double rate) {
      std::cerr << expanded << " expansions, " << static_cast<std::uint64_t>(rate) << " /s\n";
    };
    search.observer = &observer;
  }
  if (search.time_limit) {
    const auto remaining = *search.time_limit - (Clock::now() - g_start);
    if (remaining <= std::chrono::duration<double>::zero()) {
      std::cerr << "planner: time limit reached\n";
      return finish("out-of-time", kOutOfTime);
    }
    search.time_limit = remaining;
  }
  searching = true;
  planner::SolveResult result;
  try {
    result = planner::solve(task, solve_options);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& error) {
    std::cerr << "planner: internal error during the search: " << error.what() << '\n';
    return finish("internal-error", kSearchCriticalError, "internal");
  }
  searching = false;
  {
    std::lock_guard lock(g_stats_mutex);
    const auto& s = result.search_statistics;
    g_stats.expanded = s.expanded;
    g_stats.generated = s.generated;
    g_stats.evaluated = s.evaluated;
    g_stats.search = s.search_seconds;
    g_stats.plan_length = result.plan.steps.size();
    g_stats.plan_cost = result.plan.cost;
  }
  int code = kCriticalError;
  switch (result.status) {
    case planner::SearchStatus::Solved: code = kSolved; break;
    case planner::SearchStatus::Unsolvable: code = kUnsolvable; break;
    case planner::SearchStatus::Exhausted: code = kExhausted; break;
    case planner::SearchStatus::OutOfTime: code = kOutOfTime; break;
    case planner::SearchStatus::OutOfMemory: code = kOutOfMemory; break;
  }
  if (result.status == planner::SearchStatus::Solved) {
    const std::string plan = planner::to_ipc_plan(result.plan);
    std::cout << plan;
    bool written = stdout_written();
    if (vm["plan-file"].as<std::string>() != "-") {
      try {
        support::write_output_file(vm["plan-file"].as<std::string>(), plan);
      } catch (const support::OutputFileError& error) {
        std::cerr << "planner: " << error.what() << '\n';
        written = false;
      }
    }
    if (!written) {
      std::cerr << "planner: a plan was found (" << result.plan.steps.size() << " steps, cost "
                << result.plan.cost << ") but could not be written\n";
      return finish("output-error", kCriticalError, "output");
    }
    if (!quiet) {
      std::cerr << "solved: " << result.plan.steps.size() << " steps, cost " << result.plan.cost
                << ", " << result.search_statistics.expanded << " expanded in "
                << result.search_statistics.search_seconds << " s\n";
    }
  } else {
    std::cerr << "no plan: " << planner::to_string(result.status) << '\n';
  }
  return finish(planner::to_string(result.status), code);
}

// Memory kept back so that an out-of-memory outcome can still be reported and written.
char* g_reserve = nullptr;

}  // namespace

int main(int argc, char** argv) {
  g_start = Clock::now();
  g_reserve = new char[8 << 20];
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" ||
      arguments[0] == "help") {
    std::cout << usage();
    return arguments.empty() ? kUsageError : kSolved;
  }
  if (arguments[0] == "--version") {
    std::cout << support::version_line("planner") << '\n';
    return stdout_written() ? kSolved : kCriticalError;
  }
  const std::string command = arguments[0];
  arguments.erase(arguments.begin());
  try {
    int code = kUsageError;
    if (command == "check") {
      code = run_check(arguments);
    } else if (command == "solve") {
      code = run_solve(arguments);
    } else if (command == "validate") {
      code = run_validate(arguments);
    } else {
      std::cerr << "planner: unknown command '" << command << "'\n" << usage();
    }
    return stdout_written() ? code : kCriticalError;
  } catch (const planner::LoadError& error) {
    std::cerr << error.sources().render(error.diagnostics());
    const auto& exit = input_error_exit(error.kind());
    return finish(exit.status, exit.code, grammar::to_string(error.kind()));
  } catch (const grammar::ParseError& error) {
    for (const auto& diagnostic : error.diagnostics()) std::cerr << grammar::render(diagnostic, {});
    const auto& exit = input_error_exit(error.kind());
    return finish(exit.status, exit.code, grammar::to_string(error.kind()));
  } catch (const po::error& error) {
    std::cerr << "planner " << command << ": " << error.what() << '\n';
    return finish("usage-error", kUsageError, "usage");
  } catch (const support::OptionValueError& error) {
    std::cerr << "planner " << command << ": " << error.what() << '\n';
    return finish("usage-error", kUsageError, "usage");
  } catch (const std::bad_alloc&) {
    delete[] g_reserve;
    g_reserve = nullptr;
    std::fputs("planner: out of memory\n", stderr);
    return finish("out-of-memory", kOutOfMemory);
  } catch (const std::exception& error) {
    std::cerr << "planner: internal error: " << error.what() << '\n';
    return finish("internal-error", kCriticalError, "internal");
  }
}
