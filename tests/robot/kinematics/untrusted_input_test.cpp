// URDF files and command-line numbers from outside: a URDF nested deeper than a parser's stack,
// a device instead of a file, NaN joints. Each ends in a clear error naming the file or option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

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

// Found by fuzz_urdf: a joint cycle leaked urdfdom's whole link tree, and a joint from a link
// to itself made the walk from the tip run until memory ran out.
TEST(UntrustedUrdf, JointGraphsThatAreNotTreesAreRefusedNamingTheJoints) {
  const std::string links = R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>)";
  const auto joint = [](const std::string& name, const std::string& parent,
                        const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/></joint>";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {joint("j1", "a", "b") + joint("j2", "b", "b"), "joint 'j2' connects link 'b' to itself"},
      {joint("j1", "a", "b") + joint("j2", "c", "b"),
       "link 'b' is the child of two joints, 'j1' and 'j2'"},
      {joint("j1", "b", "c") + joint("j2", "c", "b"), "form a cycle"},
  };
  for (const auto& [joints, expected] : cases) {
    const std::string urdf = links + joints + "</robot>";  // clang 14 cannot capture a binding
    const ModelError error =
        model_error_of([&] { load_chain_from_string(urdf, "a", "b", "graph.urdf"); });
    EXPECT_EQ(error.cause(), ModelErrorCause::malformed_urdf) << joints;
    EXPECT_NE(std::string(error.what()).find("graph.urdf: malformed URDF: "), std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
  // A tree with a side branch is fine.
  const std::string revolute =
      R"(<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>)"
      R"(<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";
  EXPECT_EQ(load_chain_from_string(links + revolute + joint("j2", "a", "c") + "</robot>", "a", "b",
                                   "tree.urdf")
                .joint_count(),
            1);
}

// Found by fuzz_urdf: tinyxml read past the end of a name that ended in a truncated UTF-8
// character.
TEST(UntrustedUrdf, TextThatIsNotUtf8IsRefusedBeforeParsing) {
  const std::string truncated = "<robot name=\"r\"><link name=\"a\xEC\xEC\"/><link n\xEC";
  const ModelError error =
      model_error_of([&] { load_chain_from_string(truncated, "a", "b", "binary.urdf"); });
  EXPECT_EQ(error.cause(), ModelErrorCause::malformed_urdf);
  EXPECT_NE(std::string(error.what()).find("binary.urdf: malformed URDF: not UTF-8 text (byte 29 is NUL"),
            std::string::npos)
      << error.what();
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
    EXPECT_EQ(result.exit_code, 2) << option << "\n" << result.error_output;
  }
  const auto fine = run_program(kRobot + " fk " + arm + " --joints 0,0,0,0,0,0", 30);
  EXPECT_EQ(fine.exit_code, 0) << fine.error_output;
}

}  // namespace
}  // namespace lookahead::robot::kinematics
