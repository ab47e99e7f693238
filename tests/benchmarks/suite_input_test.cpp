// `suite run`'s inputs: the suite file through the guarded reader (a directory, a device or a
// FIFO is an error naming the file, never a hang) and the limits through the planner's
// option-value checks (a bad --time-limit or --memory-limit is a usage error naming it).
#include <sys/stat.h>

#include <string>
#include <vector>

#include "suite_test_support.hpp"

namespace {

using namespace suite_test;

// `suite run` under `timeout`: a hang ends the test with exit 124 instead of blocking it.
CommandResult run_suite_bounded(const fs::path& scratch, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"/usr/bin/timeout",
                                   "-k",
                                   "5",
                                   "30",
                                   suite_binary().string(),
                                   "run",
                                   "--planner",
                                   planner_for_tests().string(),
                                   "--out",
                                   (scratch / "out").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_command(argv, scratch);
}

TEST(SuiteInput, SuiteFileThatIsNotARegularFileIsAnErrorNamingIt) {
  TempDir dir("input-kinds");
  const fs::path fifo = dir.path / "suite.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path folder = dir.path / "folder";
  fs::create_directories(folder);
  for (const fs::path& file : {folder, fs::path("/dev/zero"), fifo}) {
    auto result = run_suite_bounded(dir.path, {"--suite", file.string()});
    EXPECT_NE(result.exit_code, 0) << file;
    EXPECT_NE(result.exit_code, 124) << file << ": hung";
    EXPECT_NE(result.err.find(file.string() + ": not a regular file"), std::string::npos)
        << file << "\n"
        << result.err;
  }
}

TEST(SuiteInput, BadTimeAndMemoryLimitsAreUsageErrorsNamingTheOption) {
  TempDir dir("input-limits");
  const fs::path suite = write_suite(dir.path, "");
  const std::vector<std::vector<std::string>> bad = {
      {"--time-limit", "inf"}, {"--time-limit", "1e300"}, {"--time-limit", "-1"},
      {"--time-limit", "0"},   {"--time-limit", "nan"},   {"--memory-limit", "-5"},
      {"--memory-limit", "0"}, {"--memory-limit", "inf"}, {"--memory-limit", "1e300"}};
  for (const auto& option : bad) {
    auto result = run_suite_bounded(dir.path, {"--suite", suite.string(), option[0], option[1]});
    EXPECT_EQ(result.exit_code, 2) << option[0] << " " << option[1] << "\n" << result.err;
    EXPECT_NE(result.err.find(option[0] + ":"), std::string::npos)
        << option[0] << " " << option[1] << "\n"
        << result.err;
  }
}

TEST(SuiteInput, BadLimitsInTheSuiteFileNameTheFileLineAndDirective) {
  TempDir dir("input-file-limits");
  const std::vector<std::string> bad = {"time-limit inf",        "time-limit 1e300",
                                        "time-limit -1",         "memory-limit -5",
                                        "memory-limit inf",      "memory-limit 1e300",
                                        "problems-per-domain 0", "problems-per-domain 1e300"};
  for (const std::string& line : bad) {
    const fs::path suite = write_suite(dir.path, line + "\n");
    auto result = run_suite_bounded(dir.path, {"--suite", suite.string()});
    EXPECT_EQ(result.exit_code, 1) << line << "\n" << result.err;
    const std::string directive = line.substr(0, line.find(' '));
    EXPECT_NE(result.err.find("test.suite:2: " + directive + ":"), std::string::npos)
        << line << "\n"
        << result.err;
  }
}

TEST(SuiteInput, LimitsWithUnitsAreAccepted) {
  TempDir dir("input-units");
  const fs::path suite = write_suite(dir.path, "time-limit 1m\nmemory-limit 2G\n");
  auto listed = run_command({suite_binary().string(), "list", "--suite", suite.string()}, dir.path);
  EXPECT_EQ(listed.exit_code, 0) << listed.err;
  auto result = run_suite_bounded(dir.path, {"--suite", suite.string(), "--time-limit", "30s",
                                             "--memory-limit", "1G", "--no-progress"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  const auto records = read_jsonl(dir.path / "out" / "results.jsonl");
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records[0].at("time_limit"), 30.0);
  EXPECT_EQ(records[0].at("memory_limit_mb"), 1024);
}

}  // namespace
