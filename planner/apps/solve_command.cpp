// `planner solve`: options to SolveOptions, limits, the library's solve(), the outcome to an
// exit code, the plan file and the statistics.

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "command_line.hpp"
#include "commands.hpp"
#include "embedded_default.hpp"
#include "exit_codes.hpp"
#include "find_domain.hpp"
#include "numbered_plan_files.hpp"
#include "lookahead/planner/planner.hpp"
#include "lookahead/support/option_values.hpp"
#include "lookahead/support/output_file.hpp"
#include "lookahead/support/sanitizers.hpp"
#include "watchdog.hpp"

namespace lookahead::planner_cli {

namespace po = boost::program_options;
using Clock = std::chrono::steady_clock;

namespace {

po::options_description solve_options() {
  po::options_description options("solve options");
  const std::string search_help =
      search_names() +
      " (default lama-first with type-based exploration; lazy-gbf with ff for conditional "
      "effects and derived predicates, and with --heuristic alone)";
  const std::string heuristic_help = heuristic_names() + " (default ff; lmcut for astar)";
  // clang-format off
  options.add_options()
      ("search", po::value<std::string>(), search_help.c_str())
      ("heuristic", po::value<std::string>(), heuristic_help.c_str())
      ("weight", po::value<std::string>()->default_value("2"), "weight of wastar and lama-wastar (1 to 1e6)")
      ("preferred", "use preferred operators (FF's helpful actions); on by default for the default search")
      ("exploration", po::value<std::string>(), "lazy-gbf and lama-first: type (default; also alternate with a type-based (h, g) open list) | none (the aliases have none)")
      ("seed", po::value<std::string>()->default_value("1"), "seed of the random choices of type-based exploration (0 to 2^32-1)")
      ("landmarks", po::value<std::string>(), "lama-first's landmarks: rhw (default; RHW's, with disjunctive ones) | hm1 (h^m with m = 1: every fact landmark of the delete relaxation)")
      ("optimal", "optimal plans: A* with LM-cut (unless --search/--heuristic say otherwise)")
      ("alias", po::value<std::string>(), "a named configuration, as Fast Downward's: lama-first | lama (anytime: each better plan to PLAN-FILE.1, .2, ...)")
      ("plan-file", po::value<std::string>()->default_value("sas_plan"), "write the plan to this file as well as to stdout ('-': stdout only)")
      ("time-limit", po::value<std::string>(), "for the whole run: 30, 30s, 5m, 1h (no unit: seconds); exit 23 when reached")
      ("memory-limit", po::value<std::string>(), "address-space limit: 512M, 2G (no unit: MiB), at most the machine's memory; exit 22 when reached")
      ("stats-json", po::value<std::string>(), "write statistics as one JSON object to this file")
      ("strict", "undeclared requirements are errors")
      ("quiet,q", "no progress output on stderr")
      ("help,h", "this help");
  // clang-format on
  return options;
}

// --alias NAME instead of the options that choose a search.
planner::SearchOptions alias_options(const po::variables_map& vm) {
  for (const char* chooser :
       {"search", "heuristic", "optimal", "preferred", "exploration", "landmarks"}) {
    if (vm.count(chooser)) throw UsageError(std::string("--alias cannot be combined with --") + chooser);
  }
  const std::string name = vm["alias"].as<std::string>();
  auto search = planner::named_configuration(name);
  if (!search) {
    std::string names;
    for (const auto alias : planner::configuration_names()) names += (names.empty() ? "" : " | ") + std::string(alias);
    throw UsageError("unknown alias '" + name + "' (" + names + ")");
  }
  search->random_seed = static_cast<std::uint32_t>(
      support::parse_integer(vm["seed"].as<std::string>(), "--seed", 0, UINT32_MAX));
  return *search;
}

// --search, --heuristic, --weight, --preferred, --exploration, --seed, --landmarks, --optimal.
planner::SearchOptions search_options(const po::variables_map& vm) {
  if (vm.count("alias")) return alias_options(vm);
  planner::SearchOptions search;
  const bool optimal = vm.count("optimal") > 0;
  search.algorithm = optimal ? planner::SearchAlgorithm::AStar
                             : planner::default_search_algorithm(vm.count("heuristic") > 0);
  search.heuristic = optimal ? planner::HeuristicKind::LmCut : planner::HeuristicKind::FF;
  if (vm.count("search")) {
    const std::string name = vm["search"].as<std::string>();
    const auto algorithm = planner::parse_search_algorithm(name);
    if (!algorithm) throw UsageError("unknown search '" + name + "' (" + search_names() + ")");
    search.algorithm = *algorithm;
    // A* is for optimal plans: without --heuristic it takes an admissible one.
    if (*algorithm == planner::SearchAlgorithm::AStar) search.heuristic = planner::HeuristicKind::LmCut;
  }
  if (vm.count("heuristic")) {
    const std::string name = vm["heuristic"].as<std::string>();
    const auto heuristic = planner::parse_heuristic(name);
    if (!heuristic) throw UsageError("unknown heuristic '" + name + "' (" + heuristic_names() + ")");
    search.heuristic = *heuristic;
  }
  search.weight = support::parse_finite(vm["weight"].as<std::string>(), "--weight", 1.0, 1e6);
  const bool default_configuration = !optimal && !vm.count("search") && !vm.count("heuristic");
  search.preferred_operators = vm.count("preferred") > 0 || default_configuration;
  if (vm.count("exploration")) {
    const std::string exploration = vm["exploration"].as<std::string>();
    if (exploration != "type" && exploration != "none") {
      throw UsageError("unknown exploration '" + exploration + "' (type | none)");
    }
    search.type_exploration = exploration == "type";
  }
  search.random_seed = static_cast<std::uint32_t>(
      support::parse_integer(vm["seed"].as<std::string>(), "--seed", 0, UINT32_MAX));
  if (vm.count("landmarks")) {
    const std::string landmarks = vm["landmarks"].as<std::string>();
    const auto generator = planner::parse_landmark_generator(landmarks);
    if (!generator) throw UsageError("unknown landmarks '" + landmarks + "' (rhw | hm1)");
    search.landmarks = *generator;
  }
  return search;
}

// --memory-limit: a size with units, refused when the machine does not have that much.
std::uint64_t memory_limit_bytes(const std::string& text) {
  const std::uint64_t bytes = support::parse_memory_bytes(text, "--memory-limit");
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page_size > 0) {
    const auto physical = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
    if (bytes > physical) {
      throw support::OptionValueError("--memory-limit: '" + text + "' is more than this machine's " +
                                      std::to_string(physical >> 20) + " MiB of memory");
    }
  }
  return bytes;
}

void apply_memory_limit(std::uint64_t bytes, planner::SearchOptions& search) {
  search.memory_limit_mb = bytes >> 20;
#if !defined(LOOKAHEAD_ADDRESS_SANITIZER)
  // The sanitizers reserve terabytes of address space: under them only the search's own
  // accounting (memory_limit_mb) applies.
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(bytes);
  if (setrlimit(RLIMIT_AS, &limit) != 0) std::perror("planner: setrlimit");
#endif
}

// The positional files as DOMAIN PROBLEM (a lone problem finds its domain), or none.
std::vector<std::string> task_files(const po::variables_map& vm) {
  auto files = positional_files(vm);
  if (files.size() > 2) {
    throw UsageError("expected [DOMAIN] PROBLEM (or nothing for the embedded task)");
  }
  if (files.size() != 1) return files;
  if (const auto domain = find_domain_file(files[0])) {
    files.insert(files.begin(), *domain);
    return files;
  }
  std::string tried;
  for (const auto& candidate : domain_candidates(files[0])) tried += ' ' + candidate;
  throw UsageError("no domain file for " + files[0] + " by Fast Downward's naming rules (tried" +
                   tried + "); give DOMAIN PROBLEM");
}

planner::PlanningProblem load(const std::vector<std::string>& files, bool strict) {
  const grammar::ParseOptions parse_options{strict};
  if (!files.empty()) return planner::load_files(files[0], files[1], parse_options);
  return planner::load_strings(embedded::kDomain, embedded::kProblem, parse_options,
                               embedded::kDomainLabel, embedded::kProblemLabel);
}

// Progress on stderr (unless quiet), statistics after each phase, the watchdog's flag.
class Reporter {
 public:
  // `numbered` (may be null): where an anytime search's plans go as they are found.
  Reporter(bool quiet, RunStatistics& statistics, NumberedPlanFiles* numbered)
      : quiet_(quiet), statistics_(statistics), numbered_(numbered) {
    observer_.on_phase_start = [this](planner::SolvePhase phase) {
      if (phase == planner::SolvePhase::Search) searching_ = true;
    };
    observer_.on_phase_end = [this](planner::SolvePhase phase, const planner::SolveResult& so_far) {
      if (phase == planner::SolvePhase::Search) searching_ = false;
      if (phase == planner::SolvePhase::Ground) {
        task_ = so_far.task;
        if (numbered_ != nullptr) numbered_->set_task(so_far.task);
      }
      statistics_.update(so_far);
      if (!quiet_) print(phase, so_far);
    };
    if (!quiet_) report_search_progress();
    search_.on_plan_found = [this](const std::vector<planner::OperatorId>& plan,
                                   planner::Cost cost) {
      const std::size_t steps = task_ ? planner::plan_steps(*task_, plan).size() : plan.size();
      if (!quiet_) std::cerr << "plan found: " << steps << " steps, cost " << cost << '\n';
      statistics_.plan_found(steps, cost,
                             numbered_ != nullptr ? numbered_->write(plan, cost) : std::string());
    };
  }
  Reporter(const Reporter&) = delete;
  Reporter& operator=(const Reporter&) = delete;

  void attach(planner::SolveOptions& options) const {
    options.observer = &observer_;
    options.search.observer = &search_;
  }
  const std::atomic<bool>& searching() const { return searching_; }

 private:
  void report_search_progress() {
    search_.on_new_best_h = [](planner::Cost h, std::uint64_t expanded) {
      std::cerr << "new best h = " << h << " after " << expanded << " expansions\n";
    };
    search_.on_new_f_layer = [](planner::Cost f, std::uint64_t expanded) {
      std::cerr << "f = " << f << " after " << expanded << " expansions\n";
    };
    search_.on_progress = [](std::uint64_t expanded, double rate) {
      std::cerr << expanded << " expansions, " << static_cast<std::uint64_t>(rate) << " /s\n";
    };
  }

  static void print(planner::SolvePhase phase, const planner::SolveResult& so_far) {
    if (phase == planner::SolvePhase::Parse) {
      std::cerr << "parsed in " << so_far.parse_seconds << " s\n";
    } else if (phase == planner::SolvePhase::Ground) {
      const auto& grounding = so_far.grounding_statistics;
      std::cerr << "grounded: " << so_far.facts << " facts, " << so_far.operators << " operators, ";
      if (so_far.task && so_far.task->has_axioms()) {
        std::cerr << so_far.task->derived_facts.size() << " derived facts, "
                  << so_far.task->axioms.size() << " axioms, ";
      }
      std::cerr << so_far.mutex_groups << " mutex groups in "
                << grounding.translate_seconds + grounding.ground_seconds << " s\n";
    }
  }

  bool quiet_;
  RunStatistics& statistics_;
  NumberedPlanFiles* numbered_;
  std::shared_ptr<const planner::GroundTask> task_;  // once grounded: what plans' ids name
  planner::SolveObserver observer_;
  planner::SearchObserver search_;
  std::atomic<bool> searching_{false};
};

// Prints and writes the plan (an anytime search's are in the numbered files already); false
// (after a message) when it could not be written.
bool write_plan(const planner::SolveResult& result, const std::string& plan_file,
                const NumberedPlanFiles* numbered) {
  const std::string plan = planner::to_ipc_plan(result.plan);
  std::cout << plan;
  bool written = stdout_written();
  if (numbered != nullptr) {
    written = written && !numbered->failed() && numbered->written() > 0;
  } else if (plan_file != "-") {
    try {
      support::write_output_file(plan_file, plan);
    } catch (const support::OutputFileError& error) {
      std::cerr << "planner: " << error.what() << '\n';
      written = false;
    }
  }
  if (!written) {
    std::cerr << "planner: a plan was found (" << result.plan.steps.size() << " steps, cost "
              << result.plan.cost << ") but could not be written\n";
  }
  return written;
}

int report_outcome(const planner::SolveResult& result, const std::string& plan_file,
                   const NumberedPlanFiles* numbered, bool quiet, RunStatistics& statistics) {
  const std::string status = planner::to_string(result.status);
  if (result.unsolvable_by_grounding) {
    std::cerr << "no plan: the goal is unreachable even in the delete relaxation\n";
    return statistics.finish(status, kUnsolvableByGrounding);
  }
  if (result.status != planner::SearchStatus::Solved) {
    std::cerr << "no plan: " << status << '\n';
    return statistics.finish(status, search_exit_code(result.status));
  }
  if (!write_plan(result, plan_file, numbered)) return statistics.finish("output-error", kCriticalError, "output");
  if (!quiet) {
    std::cerr << "solved: " << result.plan.steps.size() << " steps, cost " << result.plan.cost
              << ", " << result.search_statistics.expanded << " expanded in "
              << result.search_statistics.search_seconds << " s\n";
  }
  return statistics.finish(status, kSolved);
}

}  // namespace

int run_solve(const std::vector<std::string>& arguments, RunStatistics& statistics) {
  const auto start = Clock::now();
  const auto parsed = parse_arguments(arguments, solve_options());
  if (!parsed) return kSolved;  // --help
  const po::variables_map& vm = *parsed;
  if (vm.count("stats-json")) statistics.set_path(vm["stats-json"].as<std::string>());
  const std::vector<std::string> files = task_files(vm);
  const bool quiet = vm.count("quiet") > 0;
  planner::SolveOptions options;
  options.search = search_options(vm);
  const std::string plan_file = vm["plan-file"].as<std::string>();
  std::optional<NumberedPlanFiles> numbered;
  if (options.search.anytime && plan_file != "-") numbered.emplace(plan_file);
  options.implied_heuristic = vm.count("heuristic") == 0;
  options.implied_search =
      vm.count("search") + vm.count("heuristic") + vm.count("optimal") + vm.count("alias") == 0;
  std::optional<Watchdog> watchdog;
  Reporter reporter(quiet, statistics, numbered ? &*numbered : nullptr);
  reporter.attach(options);
  if (vm.count("time-limit")) {
    const std::chrono::duration<double> limit(
        support::parse_duration_seconds(vm["time-limit"].as<std::string>(), "--time-limit"));
    options.search.time_limit = limit;
    watchdog.emplace(start + std::chrono::duration_cast<Clock::duration>(limit),
                     reporter.searching(), statistics);
  }
  if (vm.count("memory-limit")) {
    apply_memory_limit(memory_limit_bytes(vm["memory-limit"].as<std::string>()), options.search);
  }
  const planner::PlanningProblem problem = load(files, vm.count("strict") > 0);
  std::cerr << problem.sources.render(problem.warnings);
  if (!quiet) {
    std::cerr << "search: " << planner::to_string(options.search.algorithm) << " + "
              << planner::to_string(options.search.heuristic)
              << (options.search.preferred_operators ? " with preferred operators\n" : "\n");
  }
  planner::SolveResult result;
  try {
    result = planner::solve(problem, options);
  } catch (const std::exception& error) {
    const bool internal = dynamic_cast<const std::bad_alloc*>(&error) == nullptr &&
                          dynamic_cast<const grammar::ParseError*>(&error) == nullptr;
    if (!internal || !reporter.searching()) throw;
    std::cerr << "planner: internal error during the search: " << error.what() << '\n';
    return statistics.finish("internal-error", kSearchCriticalError, "internal");
  }
  if (!quiet && !result.configuration_note.empty()) {
    std::cerr << "search: " << result.configuration_note << '\n';
  }
  return report_outcome(result, plan_file, numbered ? &*numbered : nullptr, quiet, statistics);
}

}  // namespace lookahead::planner_cli
