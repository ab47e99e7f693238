#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

#include "lookahead/support/stopwatch.hpp"

namespace lookahead::suite {

namespace {

std::string clock_text(double seconds) {
  long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  }
  return buffer;
}

std::string counts_text(std::size_t done, std::size_t total, std::size_t solved,
                        double elapsed_s) {
  std::string text = std::to_string(done) + "/" + std::to_string(total) + " runs, " +
                     std::to_string(solved) + " solved, " + clock_text(elapsed_s) +
                     " elapsed, ETA ";
  if (done == 0) return text + "?";
  if (done >= total) return text + "0:00";
  return text +
         clock_text(elapsed_s / static_cast<double>(done) * static_cast<double>(total - done));
}

}  // namespace

Progress::Progress(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled), terminal_(enabled && ::isatty(2) == 1),
      start_(std::chrono::steady_clock::now()) {
  if (!terminal_) return;
  ticker_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!finished_) {
      draw_locked();
      wake_.wait_for(lock, std::chrono::seconds(1));
    }
  });
}

Progress::~Progress() { finish(); }

std::string Progress::render(std::size_t done, std::size_t total, std::size_t solved,
                             double elapsed_s, int width) {
  std::string bar = "[";
  int filled = total == 0 ? width : static_cast<int>(done * static_cast<std::size_t>(width) / total);
  for (int i = 0; i < width; ++i) bar += i < filled ? '#' : '-';
  return bar + "] " + counts_text(done, total, solved, elapsed_s);
}

std::string Progress::render_line(std::size_t done, std::size_t total, std::size_t solved,
                                  double elapsed_s) {
  return "suite: " + counts_text(done, total, solved, elapsed_s);
}

double Progress::elapsed() const {
  return support::seconds_since(start_);
}

void Progress::draw_locked() {
  if (!terminal_) return;
  std::string line = render(done_, total_, solved_, elapsed(), 30);
  if (!note_.empty()) line += " (" + note_ + ")";
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
}

// A log line when the count changed and the last line is old enough (or `force`).
void Progress::line_locked(bool force) {
  if (!enabled_ || terminal_ || done_ == last_line_done_) return;
  const double now = elapsed();
  if (!force && now - last_line_ < kLineInterval) return;
  last_line_ = now;
  last_line_done_ = done_;
  std::string line = render_line(done_, total_, solved_, now);
  if (!note_.empty()) line += " (" + note_ + ")";
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

void Progress::done(bool solved) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (solved) ++solved_;
  draw_locked();
  line_locked(done_ >= total_);
}

void Progress::skip() {
  std::lock_guard lock(mutex_);
  if (total_ > 0) --total_;
  draw_locked();
}

void Progress::update(std::size_t done, std::size_t solved, const std::string& note) {
  std::lock_guard lock(mutex_);
  done_ = done;
  solved_ = solved;
  note_ = note;
  draw_locked();
  line_locked(false);
}

void Progress::message(const std::string& text) {
  std::lock_guard lock(mutex_);
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  std::fprintf(stderr, "%s\n", text.c_str());
  draw_locked();
}

void Progress::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    if (terminal_) {
      draw_locked();
      std::fprintf(stderr, "\n");
    } else {
      line_locked(true);
    }
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

}  // namespace lookahead::suite
