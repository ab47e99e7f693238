// URDF files and command-line numbers from outside: a URDF nested deeper than a parser's stack,
// a device instead of a file, NaN joints. Each ends in a clear error naming the file or option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../../program_runner.hpp"
#include "lookahead/robot/kinematics/chain_model.hpp"
#include "test_arms.hpp"

namespace lookahead::robot::kinematics {
namespace {

using lookahead::testing::run_program;

const std::string kRobot = LOOKAHEAD_BIN_DIR "/robot";

std::string deeply_nested_urdf(std::size_t levels) {
  std::string text = "<robot name=\"deep\"><link name=\"a\"/><link name=\"b\"/>";
  for (std::size_t k = 0; k < levels; ++k) text += "<visual>";
  for (std::size_t k = 0; k < levels; ++k) text += "</visual>";
  return text + "</robot>";
}

ModelError model_error_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const ModelError& error) {
    return error;
  }
  ADD_FAILURE() << "loaded";
  return ModelError(ModelErrorCause::empty_chain, "");
}

TEST(UntrustedUrdf, NestingBeyondTheParsersStackIsRefusedBeforeParsing) {
  const ModelError error = model_error_of(
      [] { load_chain_from_string(deeply_nested_urdf(50000), "a", "b", "deep.urdf"); });
  EXPECT_EQ(error.cause(), ModelErrorCause::malformed_urdf);
  EXPECT_NE(std::string(error.what()).find("deep.urdf: malformed URDF: elements nested 50001 deep"),
            std::string::npos)
      << error.what();
  // Real files are far below the limit.
  EXPECT_NO_THROW(testing::iiwa14());
}

TEST(UntrustedUrdf, DevicesAndDirectoriesAreNotRead) {
  for (const std::string path : {"/dev/zero", "/tmp"}) {
    const ModelError error = model_error_of([&] { load_chain_from_file(path, "a", "b"); });
    EXPECT_EQ(error.cause(), ModelErrorCause::unreadable_file) << path;
    EXPECT_NE(std::string(error.what()).find(path + ": not a regular file"), std::string::npos)
        << error.what();
  }
}

TEST(UntrustedUrdf, ProgramsReportInsteadOfCrashingOrHanging) {
  const std::string dir = std::filesystem::temp_directory_path() / "lookahead-deep-urdf";
  std::filesystem::create_directories(dir);
  const std::string deep = dir + "/deep.urdf";
  std::ofstream(deep) << deeply_nested_urdf(50000);
  const std::string chain = " --base a --tip b";
  for (const std::string& command :
       {"fk " + deep + chain + " --joints 0", "ik " + deep + chain + " --target 0,0,0",
        "ik-bench " + deep + chain + " --samples 1", "ik /dev/zero" + chain + " --target 0,0,0"}) {
    const auto result = run_program(kRobot + " " + command, 30);
    EXPECT_EQ(result.exit_code, 31) << command << "\n" << result.error_output;
    EXPECT_NE(result.error_output.find(command.find("/dev/zero") != std::string::npos ? "/dev/zero"
                                                                                      : "deep.urdf"),
              std::string::npos)
        << result.error_output;
  }
  std::filesystem::remove_all(dir);
}

TEST(UntrustedUrdf, NonFiniteJointsAndTargetsAreUsageErrors) {
  const std::string arm = testing::urdf_path("ur5.urdf") + " --base base_link --tip tool0";
  for (const std::string& option : {"fk " + arm + " --joints 0,nan,0,0,0,0",
                                   "fk " + arm + " --joints 0,0,inf,0,0,0",
                                   "ik " + arm + " --target 0.3,nan,0.2",
                                   "ik " + arm + " --target 0.3,0.1,0.2 --budget-ms nan"}) {
    const auto result = run_program(kRobot + " " + option, 30);
    EXPECT_EQ(result.exit_code, 30) << option << "\n" << result.error_output;
  }
  const auto fine = run_program(kRobot + " fk " + arm + " --joints 0,0,0,0,0,0", 30);
  EXPECT_EQ(fine.exit_code, 0) << fine.error_output;
}

}  // namespace
}  // namespace lookahead::robot::kinematics
