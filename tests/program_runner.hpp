#pragma once
// Runs one of the project's programs as a user would, for the tests of bad input: the shell
// command under `timeout`, so a hang fails the test (exit 124) instead of blocking the suite;
// standard error is captured for the message checks.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace lookahead::testing {

struct ProgramResult {
  int exit_code = -1;  // 124: killed by the timeout
  std::string error_output;
};

inline ProgramResult run_program(const std::string& command, int timeout_seconds = 60) {
  const std::string err_path = "/tmp/lookahead-test-stderr-" + std::to_string(::getpid());
  const std::string line = "timeout -k 5 " + std::to_string(timeout_seconds) + " " + command +
                           " >/dev/null 2>" + err_path;
  const int status = std::system(line.c_str());
  ProgramResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_path);
  std::ostringstream text;
  text << in.rdbuf();
  result.error_output = text.str();
  std::remove(err_path.c_str());
  return result;
}

}  // namespace lookahead::testing
