// `robot dxl-sim` and `robot dxl` as programs (few invocations: each loads the whole robot
// program): the simulator prints its pty path alone on the
// first line and serves until killed; `robot dxl` talks to it with the project's exit codes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "../../program_runner.hpp"

namespace {

const std::string kRobot = LOOKAHEAD_BIN_DIR "/robot";

struct SimProcess {
  pid_t pid = -1;
  std::string path;

  SimProcess() {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid = fork();
    if (pid == 0) {
      dup2(fds[1], STDOUT_FILENO);
      close(fds[0]);
      close(fds[1]);
      execl(kRobot.c_str(), "robot", "dxl-sim", "--dead", "5", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    FILE* out = fdopen(fds[0], "r");
    char line[512] = {};
    if (out && std::fgets(line, sizeof line, out)) path = line;
    if (!path.empty() && path.back() == '\n') path.pop_back();
    if (out) std::fclose(out);
  }
  ~SimProcess() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      int status = 0;
      waitpid(pid, &status, 0);
    }
  }
  // Exit status of the simulator after SIGTERM.
  int stop() {
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

int run(const std::string& args) {
  const int status = std::system((kRobot + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(DynamixelCli, SimulatorServesTheDxlCommand) {
  SimProcess sim;
  ASSERT_GT(sim.pid, 0);
  ASSERT_EQ(sim.path.rfind("/dev/pts/", 0), 0u) << sim.path;
  const std::string slow = " --latency-ms 100";  // the machine may be loaded
  EXPECT_EQ(run("dxl ping --port " + sim.path + " --id 3" + slow), 0);
  EXPECT_EQ(run("dxl ping --port " + sim.path + " --id 5 --retries 0 --latency-ms 5"),
            1);  // --dead 5
  EXPECT_EQ(run("dxl write --port " + sim.path + " --id 2 --addr torque_enable --value 3" + slow),
            2);  // out of the register's range: a bad option value
  EXPECT_EQ(run("dxl read --port " + sim.path + " --id 2 --addr p_gain" + slow), 0);
  EXPECT_EQ(run("dxl-sim --config /nonexistent.json"), 31);
  EXPECT_EQ(sim.stop(), 0);
}

TEST(DynamixelCli, SimulatorRefusesADeviceAsConfiguration) {
  const auto result = lookahead::testing::run_program(kRobot + " dxl-sim --config /dev/zero", 30);
  EXPECT_EQ(result.exit_code, 31) << result.error_output;
  EXPECT_NE(result.error_output.find("/dev/zero: not a regular file"), std::string::npos)
      << result.error_output;
}

TEST(DynamixelCli, IdWriteAwaitsTheNewIdAndRefusesADuplicate) {
  SimProcess sim;
  ASSERT_GT(sim.pid, 0);
  const std::string bus = " --port " + sim.path + " --latency-ms 100";
  // ID 7 exists (the right finger): refused, and servo 2 keeps its ID.
  const auto duplicate = lookahead::testing::run_program(
      kRobot + " dxl write --id 2 --addr id --value 7" + bus, 30);
  EXPECT_EQ(duplicate.exit_code, 2) << duplicate.error_output;
  EXPECT_NE(duplicate.error_output.find("ID 7 already answers"), std::string::npos)
      << duplicate.error_output;
  EXPECT_EQ(run("dxl ping --id 2" + bus), 0);
  // A free ID: success, reported as such, and the servo answers under it.
  const auto moved =
      lookahead::testing::run_program(kRobot + " dxl write --id 2 --addr id --value 20" + bus, 30);
  EXPECT_EQ(moved.exit_code, 0) << moved.error_output;
  EXPECT_EQ(run("dxl ping --id 20" + bus), 0);
  EXPECT_EQ(run("dxl ping --retries 0 --id 2" + bus), 1);
}

// Fast Downward's convention (argparse): a bad command line exits 2 in every robot command;
// `robot --help` prints the exit-code table.
TEST(RobotCli, BadCommandLinesExitTwoInEveryCommand) {
  const std::string urdf = LOOKAHEAD_SOURCE_DIR "/robot/urdf/ur5.urdf --base base_link --tip tool0";
  for (const std::string& args :
       {std::string(""), std::string("no-such-command"), std::string("dxl ping --no-such-option"),
        std::string("dxl-sim --no-such-option"), "fk " + urdf + " --no-such-option",
        "ik " + urdf + " --target 1,x,3",
        std::string("ik-bench --samples 5"), std::string("perceive --rgb a.png"),
        std::string("perceive --rgb a.png --depth b.png --threshold high"),
        std::string("render --scene s.json")}) {
    const auto result = lookahead::testing::run_program(kRobot + " " + args, 60);
    EXPECT_EQ(result.exit_code, 2) << "robot " << args << "\n" << result.error_output;
  }
  // An unreachable target: the best effort is reported with FD's "incomplete search" code.
  EXPECT_EQ(lookahead::testing::run_program(kRobot + " ik " + urdf + " --target 5,0,0", 60).exit_code, 12);
  FILE* help = ::popen((kRobot + " --help").c_str(), "r");
  ASSERT_NE(help, nullptr);
  std::string text;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, help)) > 0) text.append(buffer, got);
  EXPECT_EQ(::pclose(help), 0);
  for (const char* line : {"   2  bad command line", "  12  ik: the target was not reached",
                           "  31  input error", "  34  feature not in this build"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  }
}
