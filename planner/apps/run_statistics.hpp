#pragma once
// The statistics of one run (--stats-json), shared between the main thread and the watchdog:
// the first final outcome is written, once, through the checked writer. An anytime search's
// plans are listed in the order found, each with the time it took to find it.

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "lookahead/planner/planner.hpp"

namespace lookahead::planner_cli {

class RunStatistics {
 public:
  explicit RunStatistics(std::chrono::steady_clock::time_point start) : start_(start) {}

  void set_path(const std::string& path);
  // Copies the figures of the solve so far (called at the end of each phase).
  void update(const planner::SolveResult& so_far);
  // An anytime search's plan, as it is found ("plans": cost, length, seconds, file).
  void plan_found(std::size_t length, planner::Cost cost, const std::string& file);
  // Records the outcome and writes the file (first outcome only). Returns `code`, or
  // kCriticalError (after a message) when the file could not be written.
  int finish(const std::string& status, int code, const std::string& error_kind = "");

 private:
  bool write_locked();

  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::string path_;
  bool written_ = false;
  std::string status_ = "error";
  std::string error_kind_;  // syntax, semantic, unsupported, unreadable, limit, usage, ...
  int exit_code_ = 30;
  planner::SolveResult figures_;
  struct FoundPlan {
    std::size_t length;
    planner::Cost cost;
    double seconds;  // since the start of the run
    std::string file;
  };
  std::vector<FoundPlan> plans_;
};

// The checked end of standard output: false (after one message) when anything written to it
// was lost (stdout on a full disk or /dev/full).
bool stdout_written();

}  // namespace lookahead::planner_cli
