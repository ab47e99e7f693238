// Sweeps of scenario runs and their summary table.
#include "lookahead/executor/planning/sweep.hpp"

#include <chrono>
#include <future>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lookahead/support/stopwatch.hpp"

namespace lookahead::executor {

SweepRun judge_run(const ScenarioRunResult& r, double wall_seconds) {
  SweepRun run;
  run.scenario = r.scenario.name;
  run.seed = r.scenario.seed;
  run.layout = r.scenario.layout;
  run.status = r.run.status;
  run.steps = static_cast<int>(r.run.steps.size());
  run.replans = r.run.replans;
  run.failed_actions = r.run.failed_actions;
  run.wall_seconds = wall_seconds;
  for (const StepRecord& step : r.run.steps) {
    run.time_sum.detection += step.times.detection;
    run.time_sum.localisation += step.times.localisation;
    run.time_sum.estimation += step.times.estimation;
    run.time_sum.planning += step.times.planning;
    run.time_sum.motion += step.times.motion;
  }
  const ScenarioExpectation& expected = r.scenario.expected;
  if (r.run.status != expected.status) {
    run.why = std::string("ended '") + to_string(r.run.status) + "' (exit " +
              std::to_string(exit_code(r.run.status)) + "), expected '" + to_string(expected.status) +
              "': " + r.run.reason;
  } else if (expected.status == RunStatus::goal_reached && !r.world.ok()) {
    run.why = "the executor believes the goal holds, the world says: " + describe(r.world);
  } else if (expected.status == RunStatus::objects_unreachable &&
             (r.run.excluded.size() != std::size_t(expected.unreachable_objects) ||
              r.world.table.size() != std::size_t(expected.unreachable_objects) ||
              !r.world.bananas_below_apples)) {
    run.why = "wrong objects left out: " + r.run.reason + "; world: " + describe(r.world);
  } else if (expected.status == RunStatus::no_plan && r.run.actions != 0) {
    run.why = "acted before proving the goal unreachable";
  }
  run.right = run.why.empty();
  return run;
}

std::vector<SweepRun> run_sweep(const SweepOptions& options) {
  const std::vector<std::string> names = options.scenarios.empty() ? scenario_names() : options.scenarios;
  std::vector<std::pair<std::string, std::uint32_t>> cases;
  for (const auto& name : names) {
    for (std::uint32_t seed : options.seeds) cases.emplace_back(name, seed);
  }
  auto one = [&options](const std::string& name, std::uint32_t seed) {
    ScenarioRunOptions run;
    run.scenario = name;
    run.seed = seed;
    run.layout = options.layout;
    run.world = options.world;
    run.data_dir = options.data_dir;
    const auto start = std::chrono::steady_clock::now();
    try {
      const ScenarioRunResult result = run_scenario(run);
      return judge_run(result, support::seconds_since(start));
    } catch (const std::exception& error) {
      SweepRun failed;
      failed.scenario = name;
      failed.seed = seed;
      failed.layout = options.layout ? *options.layout : layout_for_seed(seed);
      failed.why = std::string("could not run: ") + error.what();
      return failed;
    }
  };
  std::vector<SweepRun> runs;
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  for (std::size_t first = 0; first < cases.size(); first += jobs) {
    std::vector<std::future<SweepRun>> batch;
    for (std::size_t i = first; i < std::min(cases.size(), first + jobs); ++i) {
      batch.push_back(std::async(std::launch::async, one, cases[i].first, cases[i].second));
    }
    for (auto& future : batch) {
      runs.push_back(future.get());
      if (options.on_run) options.on_run(runs.back());
    }
  }
  return runs;
}

std::string format_sweep_line(const SweepRun& run) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << run.scenario << " seed " << run.seed << " ("
      << to_string(run.layout) << "): "
      << (run.right ? "right" : "WRONG") << " (" << to_string(run.status) << ", " << run.replans
      << " replans, " << run.failed_actions << " failed actions, " << run.steps << " steps, "
      << run.wall_seconds << " s)";
  if (!run.right) out << ": " << run.why;
  return out.str();
}

std::string format_sweep_table(const std::vector<SweepRun>& runs) {
  struct Row {
    int right = 0, total = 0, replans = 0, steps = 0;
    PhaseTimes sum;
  };
  std::vector<std::string> order;
  std::map<std::string, Row> rows;
  Row all;
  for (const SweepRun& run : runs) {
    if (rows.find(run.scenario) == rows.end()) order.push_back(run.scenario);
    for (Row* row : {&rows[run.scenario], &all}) {
      row->right += run.right;
      ++row->total;
      row->replans += run.replans;
      row->steps += run.steps;
      row->sum.detection += run.time_sum.detection;
      row->sum.localisation += run.time_sum.localisation;
      row->sum.estimation += run.time_sum.estimation;
      row->sum.planning += run.time_sum.planning;
      row->sum.motion += run.time_sum.motion;
    }
  }
  std::ostringstream out;
  out << std::left << std::setw(21) << "scenario" << std::right << std::setw(9) << "right" << std::setw(9)
      << "replans" << std::setw(11) << "detect ms" << std::setw(11) << "locate ms" << std::setw(11)
      << "estim. ms" << std::setw(10) << "plan ms" << std::setw(10) << "motion s" << "   (means per step)\n";
  auto line = [&](const std::string& name, const Row& row) {
    const double steps = std::max(1, row.steps);
    out << std::left << std::setw(21) << name << std::right << std::setw(9)
        << (std::to_string(row.right) + "/" + std::to_string(row.total)) << std::setw(9) << row.replans
        << std::fixed << std::setprecision(2) << std::setw(11) << 1e3 * row.sum.detection / steps
        << std::setw(11) << 1e3 * row.sum.localisation / steps << std::setw(11)
        << 1e3 * row.sum.estimation / steps << std::setw(10) << 1e3 * row.sum.planning / steps
        << std::setw(10) << row.sum.motion / steps << "\n";
  };
  for (const auto& name : order) line(name, rows[name]);
  line("all", all);
  out << "\nright per layout:";
  for (const std::string& name : layout_names()) {
    int right = 0, total = 0;
    for (const SweepRun& run : runs) {
      if (name != to_string(run.layout)) continue;
      right += run.right;
      ++total;
    }
    if (total > 0) out << " " << name << " " << right << "/" << total << ";";
  }
  out << "\n";
  return out.str();
}

std::vector<std::uint32_t> parse_seed_list(const std::string& text) {
  std::vector<std::uint32_t> seeds;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto dash = item.find('-');
    try {
      const unsigned long low = std::stoul(item.substr(0, dash));
      const unsigned long high = dash == std::string::npos ? low : std::stoul(item.substr(dash + 1));
      if (high < low || high - low > 100000) throw std::invalid_argument("range");
      for (unsigned long s = low; s <= high; ++s) seeds.push_back(static_cast<std::uint32_t>(s));
    } catch (const std::exception&) {
      throw std::invalid_argument("bad seed list '" + text + "' (e.g. 1-50 or 3,8,12-14)");
    }
  }
  if (seeds.empty()) throw std::invalid_argument("empty seed list");
  return seeds;
}

}  // namespace lookahead::executor
