#pragma once
// A fresh directory under the system's temporary directory, named <prefix>-XXXXXX.
#include <stdlib.h>

#include <filesystem>
#include <string>
#include <vector>

namespace lookahead::testing {

inline std::string make_temporary_directory(const std::string& prefix) {
  const std::filesystem::path pattern =
      std::filesystem::temp_directory_path() / (prefix + "-XXXXXX");
  const std::string text = pattern.string();
  std::vector<char> name(text.begin(), text.end());
  name.push_back('\0');
  return ::mkdtemp(name.data());
}

}  // namespace lookahead::testing
