// lookahead.solve: search options from keyword arguments, planner::solve with the GIL
// released, and the result as a plain object (status name, IPC action strings, statistics).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "problem.hpp"
#include "lookahead/support/option_values.hpp"

namespace py = pybind11;

namespace lookahead::python {

namespace {

struct Result {
  std::string status;             // "solved", "unsolvable", "exhausted", "out of time", ...
  std::vector<std::string> plan;  // "(action arg ...)", in order
  planner::Cost cost = 0;
  bool unit_cost = true;
  std::uint64_t expanded = 0, generated = 0, evaluated = 0;
  double time = 0.0;         // parse + ground + search, seconds
  double search_time = 0.0;  // the search alone
  std::size_t facts = 0, operators = 0;
  std::vector<std::pair<planner::Cost, std::vector<std::string>>> plans;  // anytime: all found
  planner::Plan raw;
};

// The statuses as the Python API names them (the planner's own names use hyphens).
const char* status_name(planner::SearchStatus status) {
  switch (status) {
    case planner::SearchStatus::Solved: return "solved";
    case planner::SearchStatus::Unsolvable: return "unsolvable";
    case planner::SearchStatus::Exhausted: return "exhausted";
    case planner::SearchStatus::OutOfTime: return "out of time";
    case planner::SearchStatus::OutOfMemory: return "out of memory";
  }
  return "unknown";
}

std::string action_string(const planner::PlanStep& step) {
  std::string text = "(" + step.name;
  for (const auto& argument : step.arguments) text += " " + argument;
  return text + ")";
}

std::vector<std::string> action_strings(const planner::Plan& plan) {
  std::vector<std::string> actions;
  for (const auto& step : plan.steps) actions.push_back(action_string(step));
  return actions;
}

Result to_result(const planner::SolveResult& solved) {
  Result result;
  result.status = status_name(solved.status);
  result.plan = action_strings(solved.plan);
  for (const auto& plan : solved.plans) result.plans.emplace_back(plan.cost, action_strings(plan));
  result.cost = solved.plan.cost;
  result.unit_cost = solved.plan.unit_cost;
  result.expanded = solved.search_statistics.expanded;
  result.generated = solved.search_statistics.generated;
  result.evaluated = solved.search_statistics.evaluated;
  result.time = solved.total_seconds;
  result.search_time = solved.search_statistics.search_seconds;
  result.facts = solved.facts;
  result.operators = solved.operators;
  result.raw = solved.plan;
  return result;
}

// A limit given as a number (seconds, MiB) or as text with units ("5m", "2G").
double seconds_of(const py::handle& value) {
  if (py::isinstance<py::str>(value)) {
    return support::parse_duration_seconds(value.cast<std::string>(), "time_limit");
  }
  return support::check_finite(value.cast<double>(), "time_limit", 1e-9);
}

std::size_t megabytes_of(const py::handle& value) {
  if (py::isinstance<py::str>(value)) {
    const std::uint64_t bytes = support::parse_memory_bytes(value.cast<std::string>(), "memory_limit");
    return static_cast<std::size_t>(std::max<std::uint64_t>(1, bytes >> 20));
  }
  return static_cast<std::size_t>(support::check_finite(value.cast<double>(), "memory_limit", 1.0));
}

// "a, b, c" from a table of names or of entries with a name.
template <class Entry>
std::string names_of(std::span<const Entry> table) {
  std::string names;
  for (const Entry& entry : table) {
    if constexpr (std::is_convertible_v<Entry, std::string_view>) {
      names += (names.empty() ? "" : ", ") + std::string(entry);
    } else {
      names += (names.empty() ? "" : ", ") + std::string(entry.name);
    }
  }
  return names;
}

planner::SearchAlgorithm algorithm_of(const std::string& name) {
  if (const auto algorithm = planner::parse_search_algorithm(name)) return *algorithm;
  throw py::value_error("unknown search '" + name + "' (" + names_of(planner::search_algorithms()) +
                        ")");
}

// Without a heuristic named, A* is admissible (LM-cut, or hmax where LM-cut cannot handle the
// task) and the other searches use FF.
planner::HeuristicKind heuristic_of(const std::optional<std::string>& name,
                                    planner::SearchAlgorithm algorithm) {
  if (!name) {
    return algorithm == planner::SearchAlgorithm::AStar ? planner::HeuristicKind::LmCut
                                                        : planner::HeuristicKind::FF;
  }
  if (const auto heuristic = planner::parse_heuristic(*name)) return *heuristic;
  throw py::value_error("unknown heuristic '" + *name + "' (" + names_of(planner::heuristics()) +
                        ")");
}

// Without a search named, the command line's default (planner::default_search_algorithm).
planner::SearchAlgorithm search_of(const std::optional<std::string>& search,
                                   const std::optional<std::string>& heuristic) {
  if (search) return algorithm_of(*search);
  return planner::default_search_algorithm(heuristic.has_value());
}

// A named configuration, which no search or heuristic may accompany (as the CLI's --alias).
planner::SearchOptions configuration_of(const std::string& alias,
                                        const std::optional<std::string>& search,
                                        const std::optional<std::string>& heuristic) {
  if (search || heuristic)
    throw py::value_error("alias chooses the search: no search or heuristic with it");
  if (const auto named = planner::named_configuration(alias)) return *named;
  throw py::value_error("unknown alias '" + alias + "' (" +
                        names_of(planner::configuration_names()) + ")");
}

planner::LandmarkGenerator landmarks_of(const std::string& name) {
  if (const auto generator = planner::parse_landmark_generator(name)) return *generator;
  throw py::value_error("unknown landmarks '" + name + "' (" +
                        names_of(planner::landmark_generator_names()) + ")");
}

Result solve(const Problem& problem, const std::optional<std::string>& search,
             const std::optional<std::string>& heuristic, const py::object& time_limit,
             const py::object& memory_limit, double weight, bool preferred, bool exploration,
             std::uint32_t seed, const std::optional<std::string>& alias,
             const std::optional<std::string>& landmarks) {
  planner::SolveOptions options;
  if (alias) {
    if (landmarks) throw py::value_error("alias chooses the search: no landmarks with it");
    options.search = configuration_of(*alias, search, heuristic);
  } else {
    if (landmarks) options.search.landmarks = landmarks_of(*landmarks);
    options.search.algorithm = search_of(search, heuristic);
    options.implied_search = !search && !heuristic;
    options.search.heuristic = heuristic_of(heuristic, options.search.algorithm);
    options.implied_heuristic = !heuristic.has_value();
    options.search.weight = support::check_finite(weight, "weight", 1.0);
    options.search.preferred_operators = preferred;
    options.search.type_exploration = exploration;
    options.search.random_seed = seed;
  }
  if (!time_limit.is_none()) options.search.time_limit = std::chrono::duration<double>(seconds_of(time_limit));
  if (!memory_limit.is_none()) options.search.memory_limit_mb = megabytes_of(memory_limit);
  const planner::SolveResult solved = translate_errors(InputErrorKind::Unsupported, problem.sources, [&] {
    py::gil_scoped_release release;  // other Python threads run while this one searches
    return planner::solve(problem.planning, options);
  });
  return to_result(solved);
}

void bind_result(py::module_& module) {
  py::class_<Result>(module, "Result", "What solve() found, with its statistics.")
      .def_readonly("status", &Result::status,
                    "'solved', 'unsolvable', 'exhausted', 'out of time' or 'out of memory'")
      .def_readonly("plan", &Result::plan, "the plan's actions in IPC form, '(move a b)'")
      .def_readonly("cost", &Result::cost)
      .def_readonly("unit_cost", &Result::unit_cost, "True when the domain has no action costs")
      .def_readonly("expanded", &Result::expanded)
      .def_readonly("generated", &Result::generated)
      .def_readonly("evaluated", &Result::evaluated)
      .def_readonly("time", &Result::time, "seconds: parsing, grounding and search")
      .def_readonly("search_time", &Result::search_time)
      .def_readonly("facts", &Result::facts)
      .def_readonly("operators", &Result::operators)
      .def_readonly("plans", &Result::plans,
                    "an anytime search (alias 'lama'): every plan found as (cost, actions), "
                    "each cheaper than the one before; empty otherwise")
      .def_property_readonly("solved", [](const Result& r) { return r.status == "solved"; })
      .def(
          "ipc_plan", [](const Result& r) { return planner::to_ipc_plan(r.raw); },
          "the plan file text: one action a line, then '; cost = N (unit cost)'")
      .def("__repr__", [](const Result& r) {
        return "<lookahead.Result " + r.status + ", " + std::to_string(r.plan.size()) +
               " steps, cost " + std::to_string(r.cost) + ">";
      });
}

}  // namespace

void bind_solve(py::module_& module) {
  bind_result(module);
  module.def("solve", &solve, py::arg("problem"), py::kw_only(), py::arg("search") = py::none(),
             py::arg("heuristic") = py::none(), py::arg("time_limit") = py::none(),
             py::arg("memory_limit") = py::none(), py::arg("weight") = 2.0,
             py::arg("preferred") = true, py::arg("exploration") = true, py::arg("seed") = 1,
             py::arg("alias") = py::none(), py::arg("landmarks") = py::none(),
             "Grounds and searches `problem`; see lookahead.solve for the options.");
}

}  // namespace lookahead::python
