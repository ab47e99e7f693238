#pragma once
// Ends the process with exit 23 once the time limit has passed, even inside grounding
// (which does not poll a clock). While the search runs it gives the search a grace period
// to stop by itself, since the search honours the same limit and reports its statistics.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "run_statistics.hpp"

namespace lookahead::planner_cli {

class Watchdog {
 public:
  Watchdog(std::chrono::steady_clock::time_point deadline, const std::atomic<bool>& searching,
           RunStatistics& statistics);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  void watch(std::chrono::steady_clock::time_point deadline);

  const std::atomic<bool>& searching_;
  RunStatistics& statistics_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

}  // namespace lookahead::planner_cli
