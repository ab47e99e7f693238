// Progress on stderr: runs done, solved so far, elapsed time and an ETA.
// On a terminal, a bar redrawn once a second and after every run; otherwise (nohup, CI, a log
// file) plain lines, one per finished run but at most one every few seconds, and a last one
// at the end. Messages (invalid plans) are printed either way. Off when not enabled.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace lookahead::suite {

class Progress {
 public:
  Progress(std::size_t total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void done(bool solved);
  void skip();  // a run that will not happen (stop-after-failure)
  // Sets the counts from outside (the Slurm back end counts result files), with a note such
  // as the queue's state.
  void update(std::size_t done, std::size_t solved, const std::string& note);
  void message(const std::string& text);
  void finish();

  // "[#####-----] 12/130 runs, 10 solved, 0:35 elapsed, ETA 5:12", for the given counts.
  static std::string render(std::size_t done, std::size_t total, std::size_t solved,
                            double elapsed_s, int width);
  // "suite: 12/130 runs, 10 solved, 0:35 elapsed, ETA 5:12": the line for logs.
  static std::string render_line(std::size_t done, std::size_t total, std::size_t solved,
                                 double elapsed_s);

  // Seconds between two lines when stderr is not a terminal.
  static constexpr double kLineInterval = 2.0;

 private:
  double elapsed() const;
  void draw_locked();
  void line_locked(bool force);
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t solved_ = 0;
  std::string note_;
  bool enabled_;
  bool terminal_;
  bool finished_ = false;
  double last_line_ = -1e9;
  std::size_t last_line_done_ = static_cast<std::size_t>(-1);
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
};

}  // namespace lookahead::suite
