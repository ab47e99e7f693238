// The `executor` program: run-lookahead on the fruit task.
//
//   executor scenarios
//   executor run --scenario NAME [--seed N] [--search S] [--heuristic H] [--trace F]
//                [--world sim|fake] [--max-steps N] [--quiet] [--binding FILE [--domain FILE]]
//
// Data (bindings, domains, the arm's URDF and configs) comes from the data directory:
// $LOOKAHEAD_DATA_DIR, else <program dir>/../share/lookahead (support/data_directory.hpp).
//
// Exit codes: 0 goal reached; 10 no plan exists, 11 some objects out of reach (the others are
// done), 12 an action kept failing, 13 the planner gave up; 20 step limit; 2 bad command
// line (Fast Downward's driver: argparse), 31 bad data files, 32 the trace or standard output
// could not be written; 40 the world failed (observation, simulator, driver).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "commands.hpp"
#include "lookahead/executor/core/binding.hpp"
#include "lookahead/executor/core/layout.hpp"
#include "lookahead/executor/core/table_stack_binding.hpp"
#include "lookahead/executor/planning/planner_adapter.hpp"
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
#include "lookahead/executor/sim/manual_world.hpp"
#endif
#include "lookahead/executor/core/reporting.hpp"
#include "lookahead/executor/planning/scenario_runner.hpp"
#include "lookahead/grammar/diagnostics.hpp"
#include "lookahead/support/data_directory.hpp"
#include "lookahead/support/option_values.hpp"
#include "lookahead/support/output_file.hpp"
#include "lookahead/support/version.hpp"

namespace po = boost::program_options;
using namespace lookahead::executor;

namespace {

using lookahead::executor::app::kUsageError;
using lookahead::executor::app::sweep_command;
constexpr int kDataError = 31;
constexpr int kOutputError = 32;
constexpr int kWorldError = 40;

// A bad or missing data file: the error, and where the data directory was looked for.
int data_error(const std::exception& error) {
  std::cerr << "executor: " << error.what() << "\n"
            << "executor: data directory: " << lookahead::support::find_data_directory().describe()
            << "\n";
  return kDataError;
}

// The binding and domain files given on the command line, absolute (the scenario runner
// reads a relative binding path against the data directory).
struct TaskFiles {
  std::string binding, domain;
  void add_options(po::options_description& description) {
    description.add_options()("binding", po::value(&binding),
                              "binding file of another task (default: the fruit task)")(
        "domain", po::value(&domain), "PDDL domain, instead of the one the binding names");
  }
  static std::string absolute(const std::string& path) {
    return path.empty() ? path : std::filesystem::absolute(path).string();
  }
};

void print_usage(std::ostream& out) {
  out << "usage: executor --version\n"
         "       executor scenarios\n"
         "       executor run --scenario NAME [--seed N] [--search S] [--heuristic H]\n"
         "                    [--trace FILE] [--world sim|fake] [--max-steps N] [--quiet]\n"
         "                    [--layout L] [--binding FILE [--domain FILE]]\n"
         "       executor sweep [--scenarios all|A,B] [--seeds 1-50] [--world sim|fake] [--jobs N]\n"
         "                      [--layout L]\n"
         "       executor manual (--frames DIR | --kinect) [--camera FILE] [--no-wait]\n"
         "                    [--search S] [--heuristic H] [--trace FILE]\n"
         "                    [--binding FILE [--domain FILE]]\n"
         "\n"
         "Runs the thesis' fruit-stacking task (every fruit into the basket, bananas below\n"
         "apples) with run-lookahead and execution monitoring, in a simulated world.\n"
         "Worlds: 'sim' renders RGB-D frames of the table, detects fruit with the colour\n"
         "detector, localises them, and moves the arm with IK safe-zone motions through the\n"
         "arm driver talking to the Dynamixel simulator over a pseudo-terminal; 'fake' uses\n"
         "ground-truth observations and instant motion (for fast tests).\n"
         "Manual mode prints each action for a person to carry out and observes from\n"
         "camera frames (DIR/*_rgb.png + *_depth.png, one pair per observation) or a Kinect.\n"
         "--binding runs another task on the same table: a binding file like\n"
         "executor/bindings/basket-packing.json, whose domain path is read relative to the\n"
         "data directory ($LOOKAHEAD_DATA_DIR, else ../share/lookahead beside the program)\n"
         "unless --domain names the domain file.\n"
         << describe_layouts() <<
         "Exit codes (Fast Downward's where the meaning exists):\n"
         "   0  goal reached\n"
         "   2  bad command line (unknown option, bad option value)\n"
         "  10  no plan exists\n"
         "  11  some objects out of reach (the others are done)\n"
         "  12  an action kept failing\n"
         "  13  the planner gave up\n"
         "  20  step limit\n"
         "  31  bad data files (binding, domain, URDF, configs)\n"
         "  32  the trace or standard output could not be written\n"
         "  40  the world failed (observation, simulator, driver)\n"
         "`executor sweep` exits 1 when a run ended other than its scenario expects.\n";
}

// The trace is collected in memory and written at the end through the checked writer (a
// temporary file renamed into place), so a full disk or /dev/full is an error, not a silent
// truncation. Returns false after printing the error.
bool write_trace(const std::string& path, const std::ostringstream& trace, const char* program) {
  if (path.empty()) return true;
  try {
    lookahead::support::write_output_file(path, trace.str());
    return true;
  } catch (const lookahead::support::OutputFileError& error) {
    std::cerr << program << ": cannot write the trace: " << error.what() << "\n";
    return false;
  }
}

// Returns false after printing the usage error.
bool check_layout(const std::string& text, const char* command, std::optional<Layout>& layout) {
  if (text.empty()) return true;
  try {
    layout = parse_layout(text);
  } catch (const std::invalid_argument& error) {
    std::string names;
    for (const std::string& name : layout_names()) names += (names.empty() ? "" : ", ") + name;
    std::cerr << command << ": " << error.what() << " (one of: " << names << ")\n";
    return false;
  }
  return true;
}

int list_scenarios() {
  for (const auto& name : scenario_names()) {
    std::cout << name << "\t" << scenario_description(name) << "\n";
  }
  return 0;
}

// --seed is parsed here, not by Boost, which reads "-1" as 4294967295 for an unsigned option.
// Returns false after printing the usage error.
bool check_run_numbers(const std::string& seed_text, int max_steps, std::uint32_t& seed) {
  try {
    seed = static_cast<std::uint32_t>(
        lookahead::support::parse_integer(seed_text, "--seed", 0, 4294967295LL));
    if (max_steps <= 0) throw std::invalid_argument("--max-steps must be at least 1");
  } catch (const std::invalid_argument& error) {
    std::cerr << "executor run: " << error.what() << "\n";
    return false;
  }
  return true;
}

int run(const std::vector<std::string>& arguments) {
  po::options_description description("executor run");
  std::string scenario, search, heuristic, trace_path, layout_text, seed_text = "1",
      world = simulation_available() ? "sim" : "fake";
  std::uint32_t seed = 1;
  int max_steps = 200;
  TaskFiles task_files;
  task_files.add_options(description);
  description.add_options()("help,h", "this help")("scenario", po::value(&scenario)->required(),
                                                   "scenario name (see `executor scenarios`)")(
      "seed", po::value(&seed_text), "seed for fruit, places and disturbance timing (default 1)")(
      "search", po::value(&search), "bfs|astar|gbf|lazy-gbf|wastar|ehc (default lazy-gbf)")(
      "heuristic", po::value(&heuristic), "blind|goalcount|hmax|hadd|ff|lmcut (default ff)")(
      "trace", po::value(&trace_path), "write the JSON-lines trace to FILE")(
      "world", po::value(&world), "sim or fake")(
      "layout", po::value(&layout_text), "fruit layout (default: the seed's; see above)")(
      "max-steps", po::value(&max_steps), "give up after N actions (default 200)")("quiet,q",
                                                                                   "no step log");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(arguments).options(description).run(), vm);
    if (vm.count("help")) {
      print_usage(std::cout);
      std::cout << description;
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& error) {
    std::cerr << "executor run: " << error.what() << "\n";
    return kUsageError;
  }
  if (!check_run_numbers(seed_text, max_steps, seed)) return kUsageError;
  ScenarioRunOptions options;
  if (!check_layout(layout_text, "executor run", options.layout)) return kUsageError;
  options.scenario = scenario;
  options.seed = seed;
  options.run.max_steps = max_steps;
  if (!task_files.binding.empty()) options.binding_file = TaskFiles::absolute(task_files.binding);
  options.domain_file = TaskFiles::absolute(task_files.domain);
  try {
    options.search = search_options_from_names(search, heuristic);
    scenario_description(scenario);
  } catch (const std::invalid_argument& error) {
    std::cerr << "executor run: " << error.what() << "\n";
    return kUsageError;
  }
  if (world == "sim") {
    if (!simulation_available()) {
      std::cerr << "executor run: this build has no simulation world (robot libraries missing)\n";
      return kUsageError;
    }
    options.world = WorldKind::simulation;
  } else if (world == "fake") {
    options.world = WorldKind::fake;
  } else {
    std::cerr << "executor run: unknown world '" << world << "' (sim or fake)\n";
    return kUsageError;
  }

  StepObservers observers;
  StepLog log(std::cout);
  std::ostringstream trace_text;
  std::unique_ptr<TraceWriter> trace;
  if (!vm.count("quiet")) observers.add(&log);
  if (!trace_path.empty()) {
    trace = std::make_unique<TraceWriter>(trace_text);
    observers.add(trace.get());
  }
  options.observer = &observers;

  if (!task_files.binding.empty()) std::cout << "binding " << task_files.binding << "\n";
  std::cout << "scenario " << scenario << " (seed " << seed
            << "): " << scenario_description(scenario) << "\n";
  ScenarioRunResult result;
  try {
    result = run_scenario(options);
  } catch (const BindingError& error) {
    return write_trace(trace_path, trace_text, "executor run") ? data_error(error) : kOutputError;
  } catch (const lookahead::grammar::ParseError& error) {
    return write_trace(trace_path, trace_text, "executor run") ? data_error(error) : kOutputError;
  } catch (const WorldError& error) {
    std::cerr << "executor: world error: " << error.what() << "\n";
    return write_trace(trace_path, trace_text, "executor run") ? kWorldError : kOutputError;
  }
  if (trace) trace->write_result(result.run);
  if (!write_trace(trace_path, trace_text, "executor run")) return kOutputError;
  std::cout << "layout: " << to_string(result.scenario.layout) << ", "
            << (result.scenario.wooden_table ? "wooden" : "plain") << " table top\n";
  for (const auto& note : result.notes) std::cout << note << "\n";
  for (const auto& event : result.events) std::cout << "disturbance: " << event << "\n";
  std::cout << "\n" << final_table(result.run, scenario + ", seed " + std::to_string(seed)) << "\n";
  std::cout << "believed basket (bottom to top):";
  for (const auto& name : result.belief) std::cout << " " << name;
  std::cout << "\n";
  // The ground-truth check is the fruit task's goal; another binding's goal is its own.
  if (task_files.binding.empty()) std::cout << "world: " << describe(result.world) << "\n";
  std::cout << "result: " << to_string(result.run.status) << " (exit "
            << exit_code(result.run.status) << "): " << result.run.reason << "\n";
  return exit_code(result.run.status);
}

#if LOOKAHEAD_EXECUTOR_HAVE_SIM
int manual(const std::vector<std::string>& arguments) {
  po::options_description description("executor manual");
  std::string frames, camera, search, heuristic, trace_path;
  TaskFiles task_files;
  task_files.add_options(description);
  description.add_options()("help,h", "this help")("frames", po::value(&frames),
                                                   "folder of *_rgb.png + *_depth.png pairs")(
      "kinect", "grab frames from a Kinect (libfreenect builds only)")(
      "camera", po::value(&camera),
      "camera calibration JSON with the camera's pose in the robot frame (default: the data\n"
      "directory's robot/config/camera_kinect_v1.json, the simulated Kinect's mount)")(
      "no-wait", "do not wait for Enter after each action")("search", po::value(&search),
                                                            "search algorithm")(
      "heuristic", po::value(&heuristic), "heuristic")("trace", po::value(&trace_path),
                                                       "write the JSON-lines trace to FILE");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(arguments).options(description).run(), vm);
    po::notify(vm);
  } catch (const po::error& error) {
    std::cerr << "executor manual: " << error.what() << "\n";
    return kUsageError;
  }
  if (vm.count("help")) {
    std::cout << description;
    return 0;
  }
  if (frames.empty() == (vm.count("kinect") == 0)) {
    std::cerr << "executor manual: give exactly one of --frames DIR and --kinect\n";
    return kUsageError;
  }
  lookahead::planner::SearchOptions search_options;
  try {
    search_options = search_options_from_names(search, heuristic);
  } catch (const std::invalid_argument& error) {
    std::cerr << "executor manual: " << error.what() << "\n";
    return kUsageError;
  }
  try {
    const std::string data_dir = default_data_dir();
    const std::string binding_file = task_files.binding.empty()
                                         ? data_dir + "/executor/bindings/fruit-stacking.json"
                                         : task_files.binding;
    TableStackConfig config = load_table_stack_config(binding_file, data_dir);
    if (!task_files.domain.empty()) config.domain_path = task_files.domain;
    TableStackBinding binding(config);
    LibraryPlanner planner(binding.domain_path(), search_options);
    if (camera.empty()) camera = data_dir + "/robot/config/camera_kinect_v1.json";
    ManualWorld world(ManualWorldOptions{frames, camera, vm.count("no-wait") == 0}, std::cin,
                      std::cout);
    StepObservers observers;
    StepLog log(std::cout);
    observers.add(&log);
    std::ostringstream trace_text;
    std::unique_ptr<TraceWriter> trace;
    if (!trace_path.empty()) {
      trace = std::make_unique<TraceWriter>(trace_text);
      observers.add(trace.get());
    }
    const RunResult result = run_lookahead(binding, planner, world, world, {}, &observers);
    if (trace) trace->write_result(result);
    if (!write_trace(trace_path, trace_text, "executor manual")) return kOutputError;
    std::cout << "\n"
              << final_table(result, "manual") << "result: " << to_string(result.status)
              << " (exit " << exit_code(result.status) << "): " << result.reason << "\n";
    return exit_code(result.status);
  } catch (const BindingError& error) {
    return data_error(error);
  } catch (const lookahead::grammar::ParseError& error) {
    return data_error(error);
  } catch (const WorldError& error) {
    std::cerr << "executor: world error: " << error.what() << "\n";
    return kWorldError;
  }
}
#endif

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" ||
      arguments[0] == "help") {
    print_usage(arguments.empty() ? std::cerr : std::cout);
    return arguments.empty() ? kUsageError : 0;
  }
  if (arguments[0] == "--version") {
    std::cout << lookahead::support::version_line("executor") << "\n";
    return 0;
  }
  const std::string command = arguments[0];
  arguments.erase(arguments.begin());
  // Every command's printed results must reach standard output (stdout to /dev/full fails).
  const auto checked_stdout = [](int code) {
    try {
      lookahead::support::finish_stdout();
    } catch (const lookahead::support::OutputFileError& error) {
      std::cerr << "executor: " << error.what() << "\n";
      return code == 0 ? kOutputError : code;
    }
    return code;
  };
  try {
    if (command == "scenarios") return checked_stdout(list_scenarios());
    if (command == "run") return checked_stdout(run(arguments));
    if (command == "sweep") return checked_stdout(sweep_command(arguments));
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
    if (command == "manual") return checked_stdout(manual(arguments));
#endif
  } catch (const std::exception& error) {
    std::cerr << "executor: " << error.what() << "\n";
    return kWorldError;
  }
  std::cerr << "executor: unknown command '" << command << "'\n";
  print_usage(std::cerr);
  return kUsageError;
}
