// `executor run --binding FILE [--domain FILE]`: a second task on the table from the command
// line (executor/bindings/basket-packing.json: every fruit into the basket in any order), and
// the errors of a missing binding or domain file.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string output;
};

// build/bin/executor with `arguments` (already quoted where needed), LOOKAHEAD_DATA_DIR unset:
// the program finds its data beside itself (build/share/lookahead).
Outcome executor(const std::string& arguments) {
  const fs::path log =
      fs::temp_directory_path() / ("executor-cli-" + std::to_string(getpid()) + ".txt");
  std::string command = "env -u LOOKAHEAD_DATA_DIR ";
  command += LOOKAHEAD_BIN_DIR;
  command += "/executor ";
  command += arguments;
  command += " >";
  command += log.string();
  command += " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(log);
  return Outcome{WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

const std::string kPacking = std::string(LOOKAHEAD_SOURCE_DIR) + "/executor/bindings/basket-packing.json";

TEST(ExecutorCli, ASecondBindingRunsFromTheCommandLine) {
  // A banana appears once the apples are in: fruit-stacking must take the apples out again,
  // basket-packing just puts the banana on top.
  const Outcome packing =
      executor("run --binding " + kPacking + " --scenario banana-after-apples --world fake");
  ASSERT_EQ(packing.status, 0) << packing.output;
  EXPECT_NE(packing.output.find("binding " + kPacking), std::string::npos) << packing.output;
  EXPECT_NE(packing.output.find("(pack-on "), std::string::npos) << packing.output;
  EXPECT_EQ(packing.output.find("unpack"), std::string::npos) << packing.output;
  EXPECT_NE(packing.output.find("result: goal reached"), std::string::npos) << packing.output;

  const Outcome stacking = executor("run --scenario banana-after-apples --world fake");
  ASSERT_EQ(stacking.status, 0) << stacking.output;
  EXPECT_NE(stacking.output.find("(remove"), std::string::npos) << stacking.output;
  EXPECT_EQ(stacking.output.find("(pack-on "), std::string::npos) << stacking.output;
}

TEST(ExecutorCli, TheDomainOptionReplacesTheBindingsDomain) {
  const fs::path copy = fs::temp_directory_path() / ("packing-" + std::to_string(getpid()) + ".pddl");
  fs::copy_file(fs::path(LOOKAHEAD_SOURCE_DIR) / "pddl/basket-packing/domain.pddl", copy,
                fs::copy_options::overwrite_existing);
  const Outcome run = executor("run --binding " + kPacking + " --domain " + copy.string() +
                           " --scenario basic --world fake --quiet");
  EXPECT_EQ(run.status, 0) << run.output;
  fs::remove(copy);
  const Outcome missing = executor("run --binding " + kPacking + " --domain " + copy.string() +
                               " --scenario basic --world fake --quiet");
  EXPECT_EQ(missing.status, 31) << missing.output;
  EXPECT_NE(missing.output.find(copy.string()), std::string::npos) << missing.output;
}

TEST(ExecutorCli, AMissingBindingFileIsADataErrorThatSaysWhereDataIsLookedFor) {
  const Outcome run = executor("run --binding /nonexistent/task.json --scenario basic --world fake");
  EXPECT_EQ(run.status, 31) << run.output;
  EXPECT_NE(run.output.find("/nonexistent/task.json"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("data directory: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("share/lookahead (beside the program"), std::string::npos) << run.output;
}

}  // namespace
