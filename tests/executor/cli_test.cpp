// The executor program at its edges: a trace that cannot be written is an error with a
// non-zero exit, and option values are checked, never wrapped around.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../program_runner.hpp"

namespace {

using lookahead::testing::run_program;

const std::string kExecutor = LOOKAHEAD_BIN_DIR "/executor";
const std::string kFakeRun = kExecutor + " run --scenario basic --world fake --quiet";

TEST(ExecutorCli, UnwritableTraceIsAnError) {
  const auto full = run_program(kFakeRun + " --trace /dev/full", 120);
  EXPECT_EQ(full.exit_code, 32) << full.error_output;
  EXPECT_NE(full.error_output.find("/dev/full"), std::string::npos) << full.error_output;
  const auto missing = run_program(kFakeRun + " --trace /no/such/dir/trace.jsonl", 120);
  EXPECT_EQ(missing.exit_code, 32) << missing.error_output;
}

TEST(ExecutorCli, TraceIsWrittenWhole) {
  const std::string path = std::filesystem::temp_directory_path() / "lookahead-executor-trace.jsonl";
  std::filesystem::remove(path);
  const auto result = run_program(kFakeRun + " --trace " + path, 120);
  EXPECT_EQ(result.exit_code, 0) << result.error_output;
  std::ifstream in(path);
  std::string line, last;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    last = line;
  }
  EXPECT_GT(lines, 1);
  EXPECT_NE(last.find("\"result\""), std::string::npos) << last;  // the final record
  std::filesystem::remove(path);
}

TEST(ExecutorCli, StandardOutputThatCannotBeWrittenIsAnError) {
  const int status = std::system((kFakeRun + " >/dev/full 2>/dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 32);
}

TEST(ExecutorCli, SeedOutsideItsRangeIsAUsageError) {
  for (const std::string seed : {"-1", "4294967296", "1.5", "x"}) {
    const auto result = run_program(kFakeRun + " --seed " + seed, 60);
    EXPECT_EQ(result.exit_code, 2) << seed << "\n" << result.error_output;
    EXPECT_NE(result.error_output.find("--seed"), std::string::npos) << result.error_output;
  }
  EXPECT_EQ(run_program(kFakeRun + " --seed 4294967295", 120).exit_code, 0);
}

// Fast Downward's convention (argparse): a bad command line exits 2 in every command, and the
// help prints the exit-code table.
TEST(ExecutorCli, BadCommandLinesExitTwo) {
  for (const std::string args :
       {"", "no-such-command", "run --no-such-option", "run --scenario no-such-scenario --world fake",
        "run --scenario basic --world moon", "run --scenario basic --layout no-such-layout",
        "sweep --no-such-option", "sweep --world moon", "sweep --seeds 3-x",
        "sweep --scenarios no-such-scenario", "sweep --layout no-such-layout"}) {
    const auto result = run_program(kExecutor + " " + args, 60);
    EXPECT_EQ(result.exit_code, 2) << "executor " << args << "\n" << result.error_output;
  }
  FILE* help = ::popen((kExecutor + " --help").c_str(), "r");
  ASSERT_NE(help, nullptr);
  std::string text;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, help)) > 0) text.append(buffer, got);
  EXPECT_EQ(::pclose(help), 0);
  for (const char* line : {"   2  bad command line", "  31  bad data files", "  40  the world failed"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  }
}

}  // namespace

namespace {

std::string standard_output_of(const std::string& command, int& exit_code) {
  std::string output;
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (pipe == nullptr) return output;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  const int status = ::pclose(pipe);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

// Every program answers --version with its name, the project version and the git revision.
TEST(ProgramsCli, EveryProgramPrintsItsVersion) {
  for (const std::string program : {"executor", "robot", "planner", "suite"}) {
    const std::string path = LOOKAHEAD_BIN_DIR "/" + program;
    if (!std::filesystem::exists(path)) continue;  // suite: not built without benchmarks
    int exit_code = -1;
    const std::string output = standard_output_of(path + " --version", exit_code);
    EXPECT_EQ(exit_code, 0) << program;
    EXPECT_EQ(output.rfind(program + " (Lookahead) ", 0), 0u) << output;
    EXPECT_NE(output.find(", revision "), std::string::npos) << output;
  }
}

}  // namespace
