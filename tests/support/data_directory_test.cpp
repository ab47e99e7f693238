#include "lookahead/support/data_directory.hpp"

#include <gtest/gtest.h>

namespace lookahead::support {
namespace {

TEST(DataDirectory, TheEnvironmentOverridesTheProgramsPlace) {
  const DataDirectory found = find_data_directory("/data/lookahead", "/opt/la/bin/executor");
  EXPECT_EQ(found.path, "/data/lookahead");
  EXPECT_EQ(found.source, DataDirectory::Source::Environment);
  EXPECT_NE(found.describe().find("from LOOKAHEAD_DATA_DIR"), std::string::npos);
}

TEST(DataDirectory, OtherwiseShareLookaheadBesideTheProgramsBin) {
  for (const char* environment : {static_cast<const char*>(nullptr), ""}) {
    const DataDirectory found = find_data_directory(environment, "/opt/la/bin/executor");
    EXPECT_EQ(found.path, "/opt/la/share/lookahead");
    EXPECT_EQ(found.source, DataDirectory::Source::Executable);
  }
  EXPECT_EQ(find_data_directory(nullptr, "/work/build/./bin/planner").path,
            "/work/build/share/lookahead");
}

TEST(DataDirectory, TheRunningProgramIsKnown) {
  const auto program = executable_path();
  ASSERT_FALSE(program.empty());
  EXPECT_TRUE(program.is_absolute());
  EXPECT_EQ(program.filename(), "test_support");
}

}  // namespace
}  // namespace lookahead::support
