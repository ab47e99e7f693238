#include "lookahead/support/data_directory.hpp"

#include <cstdlib>
#include <system_error>

namespace lookahead::support {

namespace {

constexpr const char* kEnvironmentVariable = "LOOKAHEAD_DATA_DIR";

}  // namespace

std::string DataDirectory::describe() const {
  if (source == Source::Environment) return path.string() + " (from " + kEnvironmentVariable + ")";
  const std::filesystem::path program = executable_path();
  return path.string() + " (beside the program " +
         (program.empty() ? std::string("(unknown)") : program.string()) + "; " +
         kEnvironmentVariable + " overrides it)";
}

std::filesystem::path executable_path() {
  std::error_code error;
  std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return path;
}

DataDirectory find_data_directory(const char* environment,
                                  const std::filesystem::path& executable) {
  if (environment != nullptr && *environment != '\0') {
    return DataDirectory{std::filesystem::path(environment), DataDirectory::Source::Environment};
  }
  // <prefix>/bin/program -> <prefix>/share/lookahead
  const std::filesystem::path prefix = executable.parent_path().parent_path();
  return DataDirectory{(prefix / "share" / "lookahead").lexically_normal(),
                       DataDirectory::Source::Executable};
}

DataDirectory find_data_directory() {
  return find_data_directory(std::getenv(kEnvironmentVariable), executable_path());
}

std::filesystem::path data_directory() { return find_data_directory().path; }

}  // namespace lookahead::support
