#include "lookahead/support/output_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../temporary_directory.hpp"

namespace lookahead::support {
namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(OutputFile, WritesAndReplacesAtomicallyLeavingNoTemporary) {
  std::string dir = testing::make_temporary_directory("support-out");
  std::string path = dir + "/sas_plan";
  write_output_file(path, "old\n");
  write_output_file(path, "(move a b)\n; cost = 1 (unit cost)\n");
  EXPECT_EQ(contents(path), "(move a b)\n; cost = 1 (unit cost)\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

TEST(OutputFile, FullDeviceIsAnError) {
  EXPECT_THROW(write_output_file("/dev/full", "plan\n"), OutputFileError);
}

TEST(OutputFile, MissingDirectoryIsAnErrorNamingTheFile) {
  try {
    write_output_file("/no/such/dir/plan", "x");
    FAIL() << "no error";
  } catch (const OutputFileError& error) {
    EXPECT_NE(std::string(error.what()).find("/no/such/dir/plan"), std::string::npos);
  }
}

TEST(OutputFile, ADirectoryIsNotReplaced) {
  std::string dir = testing::make_temporary_directory("support-out");
  EXPECT_THROW(write_output_file(dir, "x"), OutputFileError);
  EXPECT_TRUE(std::filesystem::is_directory(dir));
  std::filesystem::remove_all(dir);
}

TEST(OutputFile, SpecialFilesAreWrittenInPlace) {
  EXPECT_NO_THROW(write_output_file("/dev/null", "plan\n"));
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

}  // namespace
}  // namespace lookahead::support
