#include "run_statistics.hpp"

#include <sys/resource.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "lookahead/support/output_file.hpp"
#include "lookahead/support/stopwatch.hpp"

namespace lookahead::planner_cli {

namespace {

long peak_memory_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

}  // namespace

void RunStatistics::set_path(const std::string& path) {
  std::lock_guard lock(mutex_);
  path_ = path;
}

void RunStatistics::update(const planner::SolveResult& so_far) {
  std::lock_guard lock(mutex_);
  figures_.status = so_far.status;
  figures_.plan = so_far.plan;
  figures_.search_statistics = so_far.search_statistics;
  figures_.grounding_statistics = so_far.grounding_statistics;
  figures_.facts = so_far.facts;
  figures_.operators = so_far.operators;
  figures_.parse_seconds = so_far.parse_seconds;
}

void RunStatistics::plan_found(std::size_t length, planner::Cost cost, const std::string& file) {
  std::lock_guard lock(mutex_);
  plans_.push_back({length, cost, support::seconds_since(start_), file});
}

int RunStatistics::finish(const std::string& status, int code, const std::string& error_kind) {
  std::lock_guard lock(mutex_);
  if (written_) return code;
  status_ = status;
  exit_code_ = code;
  error_kind_ = error_kind;
  return write_locked() ? code : kCriticalError;
}

bool RunStatistics::write_locked() {
  if (path_.empty() || written_) return true;
  written_ = true;
  const double total = support::seconds_since(start_);
  const auto& grounding = figures_.grounding_statistics;
  const auto& search = figures_.search_statistics;
  nlohmann::json plans = nlohmann::json::array();
  for (const FoundPlan& plan : plans_) {
    plans.push_back({{"cost", plan.cost},
                     {"length", plan.length},
                     {"seconds", plan.seconds},
                     {"file", plan.file}});
  }
  const nlohmann::json json = {
      {"status", status_},
      {"exit_code", exit_code_},
      {"error_kind", error_kind_},
      {"plan_length", figures_.plan.steps.size()},
      {"plan_cost", figures_.plan.cost},
      {"expanded", search.expanded},
      {"generated", search.generated},
      {"evaluated", search.evaluated},
      {"landmarks", search.landmarks},
      {"landmark_orderings", search.landmark_orderings},
      {"facts", figures_.facts},
      {"operators", figures_.operators},
      {"time",
       {{"parse", figures_.parse_seconds},
        {"ground", grounding.translate_seconds + grounding.ground_seconds},
        {"search", search.search_seconds},
        {"landmarks", search.landmark_seconds},
        {"total", total}}},
      {"peak_memory_kb", peak_memory_kb()},
      {"plans", plans},
  };
  try {
    support::write_output_file(path_, json.dump(2) + '\n');
  } catch (const support::OutputFileError& error) {
    std::cerr << "planner: cannot write the statistics: " << error.what() << '\n';
    return false;
  }
  return true;
}

bool stdout_written() {
  static bool reported = false;
  try {
    support::finish_stdout();
    return true;
  } catch (const support::OutputFileError& error) {
    if (!reported) std::cerr << "planner: " << error.what() << '\n';
    reported = true;
    return false;
  }
}

}  // namespace lookahead::planner_cli
