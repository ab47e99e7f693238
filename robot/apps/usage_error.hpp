#pragma once
// A bad command line, in every `robot` subcommand: the exception a command throws and the
// exit code the program returns for it (2, as Fast Downward's driver).

#include <stdexcept>

namespace lookahead::robot::app {

constexpr int kExitUsage = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace lookahead::robot::app
