#pragma once
// Where programs find their runtime data: domain bindings, PDDL domains, URDFs, camera and
// arm configurations, laid out as in the source tree (executor/bindings/, pddl/fruit-stacking/,
// robot/urdf/, robot/config/, ...).
//
//   const auto root = lookahead::support::data_directory();
//   load_arm_config((root / "robot/config/thesis_arm.json").string());
//
// Looked up in this order, with nothing compiled in:
//  1. $LOOKAHEAD_DATA_DIR, when set and not empty;
//  2. <directory of the running program>/../share/lookahead. An installed tree has
//     <prefix>/bin/executor beside <prefix>/share/lookahead, wherever the prefix was copied
//     to; the build tree has build/bin beside build/share/lookahead, whose folders link to the
//     source tree's (cmake/LookaheadData.cmake).
// The lookup never throws and does not check that the directory exists: a missing file is
// reported by whoever opens it, with describe() saying where the directory came from.
//
// Exceptions: none but std::bad_alloc.

#include <filesystem>
#include <string>

namespace lookahead::support {

struct DataDirectory {
  enum class Source { Environment, Executable };
  std::filesystem::path path;
  Source source = Source::Executable;
  // "/opt/la/share/lookahead (beside the program /opt/la/bin/executor; LOOKAHEAD_DATA_DIR
  // overrides it)" or "/data (from LOOKAHEAD_DATA_DIR)".
  std::string describe() const;
};

// The running program (/proc/self/exe resolved), or empty when it cannot be known.
std::filesystem::path executable_path();

DataDirectory find_data_directory();
// The lookup with its inputs given: `environment` is LOOKAHEAD_DATA_DIR's value (may be null).
DataDirectory find_data_directory(const char* environment, const std::filesystem::path& executable);

// find_data_directory().path
std::filesystem::path data_directory();

}  // namespace lookahead::support
