// Runs the fruit task's "basic" scenario in the fake world with the installed executor
// library; DATA_DIR is the installed <prefix>/share/lookahead. Exit code as `executor run`.
#include <iostream>

#include "lookahead/executor/planning/scenario_runner.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: executor_consumer DATA_DIR\n";
    return 2;
  }
  namespace executor = lookahead::executor;
  try {
    executor::ScenarioRunOptions options;
    options.scenario = "basic";
    options.world = executor::WorldKind::fake;
    options.data_dir = argv[1];
    const executor::ScenarioRunResult result = executor::run_scenario(options);
    std::cout << "result: " << executor::to_string(result.run.status) << '\n';
    return executor::exit_code(result.run.status);
  } catch (const std::exception& error) {
    std::cerr << "executor_consumer: " << error.what() << '\n';
    return 3;
  }
}
