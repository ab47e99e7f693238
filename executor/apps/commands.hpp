#pragma once
// The `executor` program's subcommands beside `run`, and the exit code every subcommand gives
// a bad command line (2, as Fast Downward's driver).

#include <string>
#include <vector>

namespace lookahead::executor::app {

constexpr int kUsageError = 2;

int sweep_command(const std::vector<std::string>& arguments);  // sweep_command.cpp

}  // namespace lookahead::executor::app
