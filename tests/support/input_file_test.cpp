#include "lookahead/support/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../temporary_directory.hpp"

namespace lookahead::support {
namespace {

InputFileProblem problem_of(const std::string& path, const InputLimits& limits = {}) {
  try {
    read_input_file(path, limits);
  } catch (const InputFileError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    return error.problem();
  }
  ADD_FAILURE() << path << " was read";
  return InputFileProblem::Unreadable;
}

TEST(InputFile, ReadsARegularFileWhole) {
  std::string dir = testing::make_temporary_directory("support-test");
  std::string path = dir + "/a.txt";
  std::ofstream(path) << "(define (domain d))\n";
  EXPECT_EQ(read_input_file(path), "(define (domain d))\n");
  std::filesystem::remove_all(dir);
}

TEST(InputFile, RefusesDevicesDirectoriesAndFifosWithoutReading) {
  EXPECT_EQ(problem_of("/dev/zero"), InputFileProblem::NotRegular);
  std::string dir = testing::make_temporary_directory("support-test");
  EXPECT_EQ(problem_of(dir), InputFileProblem::NotRegular);
  std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(problem_of(fifo), InputFileProblem::NotRegular);  // must not wait for a writer
  std::filesystem::remove_all(dir);
}

TEST(InputFile, MissingFileIsNotFound) {
  EXPECT_EQ(problem_of("/no/such/dir/file.pddl"), InputFileProblem::NotFound);
}

TEST(InputFile, CapsTheSize) {
  std::string dir = testing::make_temporary_directory("support-test");
  std::string path = dir + "/big.txt";
  std::ofstream(path) << std::string(1000, 'x');
  EXPECT_EQ(problem_of(path, InputLimits{999}), InputFileProblem::TooLarge);
  EXPECT_EQ(read_input_file(path, InputLimits{1000}).size(), 1000u);
  EXPECT_EQ(check_input_file(path, InputLimits{1000}), 1000u);
  std::filesystem::remove_all(dir);
}

TEST(InputFile, EnvironmentOverridesTheDefaultCap) {
  ::setenv("LOOKAHEAD_MAX_INPUT_BYTES", "2K", 1);
  EXPECT_EQ(default_max_input_bytes(), 2048u);
  ::unsetenv("LOOKAHEAD_MAX_INPUT_BYTES");
  EXPECT_EQ(default_max_input_bytes(), kDefaultMaxInputBytes);
}

}  // namespace
}  // namespace lookahead::support
