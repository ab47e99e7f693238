#include "process.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "lookahead/support/stopwatch.hpp"

namespace lookahead::suite {

namespace {

using Clock = std::chrono::steady_clock;

using lookahead::support::seconds_since;

// Reads a whole small /proc file with plain syscalls (no iostream per sample).
bool read_small_file(const char* path, char* buffer, std::size_t size) {
  int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  ssize_t n = ::read(fd, buffer, size - 1);
  ::close(fd);
  if (n <= 0) return false;
  buffer[n] = '\0';
  return true;
}

// In the child after fork: only async-signal-safe calls until exec.
[[noreturn]] void exec_child(const ProcessSpec& spec, char* const* argv, int error_fd,
                             pid_t parent) {
  auto fail = [error_fd]() {
    int e = errno;
    ssize_t ignored = ::write(error_fd, &e, sizeof e);
    (void)ignored;
    ::_exit(127);
  };
  ::setpgid(0, 0);
  // The runner may be killed outright: take the run with it instead of leaving an orphan.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  if (spec.memory_limit_bytes > 0 && spec.limit_address_space) {
    struct rlimit limit {};
    limit.rlim_cur = spec.memory_limit_bytes;
    limit.rlim_max = spec.memory_limit_bytes;
    if (::setrlimit(RLIMIT_AS, &limit) != 0) fail();
  }
  int in = ::open("/dev/null", O_RDONLY);
  if (in < 0 || ::dup2(in, 0) < 0) fail();
  const std::string* outputs[2] = {&spec.stdout_path, &spec.stderr_path};
  for (int i = 0; i < 2; ++i) {
    const char* path = outputs[i]->empty() ? "/dev/null" : outputs[i]->c_str();
    int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || ::dup2(fd, i + 1) < 0) fail();
  }
  if (!spec.working_dir.empty() && ::chdir(spec.working_dir.c_str()) != 0) fail();
  ::execv(argv[0], argv);
  fail();
  ::_exit(127);
}

}  // namespace

std::uint64_t process_group_rss_kb(int pgid) {
  static const long page_kb = std::max(1L, ::sysconf(_SC_PAGESIZE) / 1024);
  std::uint64_t total = 0;
  DIR* proc = ::opendir("/proc");
  if (proc == nullptr) return 0;
  char path[300];
  char buffer[1024];
  while (dirent* entry = ::readdir(proc)) {
    if (entry->d_name[0] < '0' || entry->d_name[0] > '9') continue;
    std::snprintf(path, sizeof path, "/proc/%s/stat", entry->d_name);
    if (!read_small_file(path, buffer, sizeof buffer)) continue;
    // Fields after the command name (which may hold spaces): state ppid pgrp ...
    const char* close_paren = std::strrchr(buffer, ')');
    if (close_paren == nullptr) continue;
    char state = 0;
    int ppid = 0;
    int group = 0;
    if (std::sscanf(close_paren + 1, " %c %d %d", &state, &ppid, &group) != 3) continue;
    if (group != pgid || state == 'Z') continue;
    std::snprintf(path, sizeof path, "/proc/%s/statm", entry->d_name);
    if (!read_small_file(path, buffer, sizeof buffer)) continue;
    unsigned long size_pages = 0;
    unsigned long resident_pages = 0;
    if (std::sscanf(buffer, "%lu %lu", &size_pages, &resident_pages) == 2) {
      total += static_cast<std::uint64_t>(resident_pages) * static_cast<std::uint64_t>(page_kb);
    }
  }
  ::closedir(proc);
  return total;
}

namespace {

// Forks and execs the child; throws std::system_error when it cannot be started (the child
// reports the exec errno through a close-on-exec pipe).
pid_t start_child(const ProcessSpec& spec) {
  std::vector<std::string> args = spec.argv;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int error_pipe[2];
  if (::pipe2(error_pipe, O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), "pipe");
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    int e = errno;
    ::close(error_pipe[0]);
    ::close(error_pipe[1]);
    throw std::system_error(e, std::generic_category(), "fork");
  }
  if (pid == 0) exec_child(spec, argv.data(), error_pipe[1], parent);

  ::setpgid(pid, pid);  // also from the parent, so killpg works before the child runs
  ::close(error_pipe[1]);
  int child_errno = 0;
  ssize_t got = ::read(error_pipe[0], &child_errno, sizeof child_errno);
  ::close(error_pipe[0]);
  if (got == static_cast<ssize_t>(sizeof child_errno)) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    throw std::system_error(child_errno, std::generic_category(), "cannot run " + spec.argv[0]);
  }
  return pid;
}

// Watches the running child until it exits: the limits, the memory samples, the interrupt,
// and SIGTERM then SIGKILL once it is to stop. Leaves the child unreaped (a zombie).
class Supervisor {
 public:
  Supervisor(const ProcessSpec& spec, pid_t pid, const std::atomic<bool>* interrupt,
             Clock::time_point start, ProcessResult& result)
      : spec_(spec), pid_(pid), interrupt_(interrupt), start_(start), result_(result),
        last_sample_(start), sample_period_(spec.memory_limit_bytes > 0 ? 0.05 : 0.25),
        limit_kb_(spec.memory_limit_bytes / 1024) {}

  bool stopping() const { return stopping_; }

  void watch() {
    const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
    for (;;) {
      siginfo_t info{};
      if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
          info.si_pid == pid_) {
        break;
      }
      const int wait_ms = check(seconds_since(start_));
      if (pidfd >= 0) {
        pollfd fd{pidfd, POLLIN, 0};
        ::poll(&fd, 1, wait_ms);
      } else {
        ::usleep(static_cast<useconds_t>(wait_ms) * 1000);
      }
    }
    if (pidfd >= 0) ::close(pidfd);
  }

 private:
  void stop(Termination why) {
    result_.termination = why;
    stopping_ = true;
    stop_time_ = Clock::now();
    ::killpg(pid_, SIGTERM);
    ::killpg(pid_, SIGCONT);
  }

  // One round of checks; returns how long to wait for the child before the next.
  int check(double elapsed) {
    if (!stopping_) {
      if (interrupt_ != nullptr && interrupt_->load()) {
        stop(Termination::interrupted);
      } else if (spec_.time_limit_s > 0 && elapsed > spec_.time_limit_s) {
        stop(Termination::time_limit);
      } else if (seconds_since(last_sample_) >= sample_period_) {
        last_sample_ = Clock::now();
        std::uint64_t rss = process_group_rss_kb(pid_);
        result_.peak_rss_kb = std::max(result_.peak_rss_kb, rss);
        if (limit_kb_ > 0 && rss > limit_kb_) stop(Termination::memory_limit);
      }
    } else if (!killed_ && seconds_since(stop_time_) > spec_.kill_grace_s) {
      ::killpg(pid_, SIGKILL);
      killed_ = true;
    }
    if (stopping_ || spec_.time_limit_s <= 0) return 20;
    return std::clamp(static_cast<int>((spec_.time_limit_s - elapsed) * 1000) + 1, 1, 20);
  }

  const ProcessSpec& spec_;
  pid_t pid_;
  const std::atomic<bool>* interrupt_;
  Clock::time_point start_;
  ProcessResult& result_;
  Clock::time_point last_sample_;
  double sample_period_;
  std::uint64_t limit_kb_;
  bool stopping_ = false;
  bool killed_ = false;
  Clock::time_point stop_time_{};
};

}  // namespace

ProcessResult run_process(const ProcessSpec& spec, const std::atomic<bool>* interrupt) {
  if (spec.argv.empty()) throw std::invalid_argument("run_process: empty command");
  const auto start = Clock::now();
  const pid_t pid = start_child(spec);
  ProcessResult result;
  Supervisor supervisor(spec, pid, interrupt, start, result);
  supervisor.watch();
  result.wall_time_s = seconds_since(start);
  // The leader is a zombie now, so its pid (the group id) cannot be reused yet: clean up
  // any member still alive, then reap.
  ::killpg(pid, SIGKILL);
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  result.cpu_time_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                      static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  result.peak_rss_kb = std::max(result.peak_rss_kb, static_cast<std::uint64_t>(usage.ru_maxrss));
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
    if (!supervisor.stopping()) result.termination = Termination::exited;
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
    result.exit_code = 128 + result.signal;
    if (!supervisor.stopping()) result.termination = Termination::signaled;
  }
  // A run that ended by itself but only after the limit still counts as over the limit.
  if (result.termination == Termination::exited && spec.time_limit_s > 0 &&
      result.wall_time_s > spec.time_limit_s) {
    result.termination = Termination::time_limit;
  }
  return result;
}

}  // namespace lookahead::suite
