#include "lookahead/support/version.hpp"

#include "version_info.hpp"

namespace lookahead::support {

std::string project_version() { return LOOKAHEAD_VERSION_STRING; }
std::string git_revision() { return LOOKAHEAD_GIT_REVISION_STRING; }
std::string version_line(const std::string& program) {
  return program + " (Lookahead) " + project_version() + ", revision " + git_revision();
}

}  // namespace lookahead::support
