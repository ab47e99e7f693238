#pragma once
// The project version and the git revision it was built from, for `--version`.
//
// Exceptions: none but std::bad_alloc.

#include <string>

namespace lookahead::support {

std::string project_version();  // "0.1.0"
std::string git_revision();     // "16e191f0a1b2" (+ "-dirty"), or "unknown" outside a checkout
// "NAME (Lookahead) 0.1.0, revision 16e191f0a1b2"
std::string version_line(const std::string& program);

}  // namespace lookahead::support
