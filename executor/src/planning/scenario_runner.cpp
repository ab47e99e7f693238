#include "lookahead/executor/planning/scenario_runner.hpp"

#include <filesystem>
#include <memory>

#include "lookahead/executor/core/fake_world.hpp"
#include "lookahead/executor/core/table_stack_binding.hpp"
#include "lookahead/executor/planning/planner_adapter.hpp"
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
#include "lookahead/executor/sim/sim_world.hpp"
#endif

namespace lookahead::executor {

const char* to_string(WorldKind kind) {
  return kind == WorldKind::fake ? "fake" : "simulation";
}

bool simulation_available() {
  return LOOKAHEAD_EXECUTOR_HAVE_SIM != 0;
}

ScenarioRunResult run_scenario(const ScenarioRunOptions& options) {
  ScenarioRunResult out;
  out.scenario = make_scenario(options.scenario, options.seed, options.layout);
  TableWorld world = build_world(out.scenario);

  const std::string binding_path =
      (std::filesystem::path(options.data_dir) / options.binding_file).string();
  TableStackConfig config = load_table_stack_config(binding_path, options.data_dir);
  if (!options.domain_file.empty()) config.domain_path = options.domain_file;
  config.extra_goal = out.scenario.extra_goal;
  TableStackBinding binding(config);
  LibraryPlanner planner(binding.domain_path(), options.search);

  if (options.world == WorldKind::fake) {
    FakeWorldOptions fake;
    fake.seed = options.seed;
    FakeWorld fake_world(world, fake);
    out.notes.push_back("world: fake (ground-truth observations with 2 mm noise, instant motion)");
    out.run =
        run_lookahead(binding, planner, fake_world, fake_world, options.run, options.observer);
    out.events = fake_world.events();
  } else {
#if LOOKAHEAD_EXECUTOR_HAVE_SIM
    SimWorldOptions sim;
    sim.data_dir = options.data_dir;
    sim.seed = options.seed;
    sim.wooden_table = out.scenario.wooden_table;
    SimWorld sim_world(world, sim);
    out.notes = sim_world.notes();
    out.run = run_lookahead(binding, planner, sim_world, sim_world, options.run, options.observer);
    out.events = sim_world.events();
#else
    throw WorldError("this build has no simulation world (robot libraries missing)");
#endif
  }
  out.world = check_fruit_goal(world);
  for (const auto& object : out.run.final_estimate.objects) {
    if (object.type == config.container_type) out.belief = binding.stack_of(object.name);
  }
  return out;
}

}  // namespace lookahead::executor
