#include "watchdog.hpp"

#include <cstdio>
#include <cstdlib>

#include "exit_codes.hpp"

namespace lookahead::planner_cli {

Watchdog::Watchdog(std::chrono::steady_clock::time_point deadline,
                   const std::atomic<bool>& searching, RunStatistics& statistics)
    : searching_(searching), statistics_(statistics), thread_([this, deadline] { watch(deadline); }) {}

Watchdog::~Watchdog() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Watchdog::watch(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mutex_);
  if (cv_.wait_until(lock, deadline, [this] { return done_; })) return;
  if (searching_ && cv_.wait_for(lock, std::chrono::seconds(1), [this] { return done_; })) return;
  const int code = statistics_.finish("out-of-time", kOutOfTime);
  std::fputs("planner: time limit reached\n", stderr);
  std::fflush(stdout);
  std::_Exit(code);
}

}  // namespace lookahead::planner_cli
