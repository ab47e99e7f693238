// Every installed public header says which exceptions its functions throw, in a comment line
// starting "// Exceptions:" (the README's embedding section promises it).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

TEST(PublicHeaders, EachSaysWhichExceptionsItThrows) {
  std::size_t headers = 0;
  for (const char* library : {"support", "grammar", "planner", "robot", "executor"}) {
    const fs::path include = fs::path(LOOKAHEAD_SOURCE_DIR) / library / "include";
    if (!fs::exists(include)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(include)) {
      if (entry.path().extension() != ".hpp") continue;
      ++headers;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      EXPECT_NE(text.str().find("\n// Exceptions: "), std::string::npos)
          << entry.path() << " does not say which exceptions it throws";
    }
  }
  EXPECT_GT(headers, 50u);
}

}  // namespace
