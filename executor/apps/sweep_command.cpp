// `executor sweep`: every scenario on many seeds, one line a run and a final table.
#include <boost/program_options.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "lookahead/executor/planning/sweep.hpp"

namespace po = boost::program_options;
using namespace lookahead::executor;

namespace lookahead::executor::app {

int sweep_command(const std::vector<std::string>& arguments) {
  std::string scenarios, seeds, world, layout;
  int jobs = 2;
  po::options_description options("executor sweep");
  options.add_options()("help,h", "this help")(
      "scenarios", po::value(&scenarios)->default_value("all"), "all, or names separated by commas")(
      "seeds", po::value(&seeds)->default_value("1-10"), "e.g. 1-50 or 3,8,12-14")(
      "world", po::value(&world)->default_value("sim"), "sim | fake")(
      "jobs", po::value(&jobs)->default_value(2), "runs at once (simulated servos mostly wait)")(
      "layout", po::value(&layout), "one fruit layout for every run (default: each seed's)");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(arguments).options(options).run(), vm);
    po::notify(vm);
  } catch (const po::error& error) {
    std::cerr << "executor sweep: " << error.what() << "\n" << options;
    return kUsageError;
  }
  if (vm.count("help")) {
    std::cout << options << "\n" << describe_layouts();
    return 0;
  }
  SweepOptions sweep;
  try {
    sweep.seeds = parse_seed_list(seeds);
  } catch (const std::invalid_argument& error) {
    std::cerr << "executor sweep: " << error.what() << "\n";
    return kUsageError;
  }
  if (scenarios != "all") {
    std::string name;
    for (char c : scenarios + ",") {
      if (c != ',') {
        name += c;
        continue;
      }
      if (name.empty()) continue;
      try {
        (void)scenario_description(name);
      } catch (const std::invalid_argument& error) {
        std::cerr << "executor sweep: " << error.what() << "\n";
        return kUsageError;
      }
      sweep.scenarios.push_back(name);
      name.clear();
    }
  }
  if (world != "sim" && world != "fake") {
    std::cerr << "executor sweep: --world must be sim or fake\n";
    return kUsageError;
  }
  sweep.world = world == "fake" ? WorldKind::fake : WorldKind::simulation;
  sweep.jobs = jobs;
  if (!layout.empty()) {
    try {
      sweep.layout = parse_layout(layout);
    } catch (const std::invalid_argument& error) {
      std::cerr << "executor sweep: " << error.what() << "\n";
      return kUsageError;
    }
  }
  sweep.on_run = [](const SweepRun& run) { std::cout << format_sweep_line(run) << std::endl; };
  const std::vector<SweepRun> runs = run_sweep(sweep);
  std::cout << "\n" << format_sweep_table(runs);
  for (const SweepRun& run : runs) {
    if (!run.right) return 1;
  }
  return 0;
}

}  // namespace lookahead::executor::app
