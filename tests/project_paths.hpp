#pragma once
// The project's problem folders, for the suites that read them (LOOKAHEAD_SOURCE_DIR is set
// by tests/CMakeLists.txt).
#include <filesystem>

namespace lookahead::testing {

inline const std::filesystem::path kPddlDir = std::filesystem::path(LOOKAHEAD_SOURCE_DIR) / "pddl";
inline const std::filesystem::path kIpcDir =
    std::filesystem::path(LOOKAHEAD_SOURCE_DIR) / "benchmarks" / "ipc";

}  // namespace lookahead::testing
