#pragma once
// Reading outside input: the one guarded reader every program uses.
//
//   std::string text = lookahead::support::read_input_file("domain.pddl");
//
// Only regular files are read: a directory, a device (/dev/zero), a FIFO or a socket is refused
// before anything is read, so no input can hang a program or grow its memory without bound.
// Files larger than the cap are refused too. Throws InputFileError, whose message names the
// file and the reason ("domain.pddl: not a regular file (a directory)").
//
// Exceptions: read_input_file and check_input_file throw InputFileError (see above).

#include <cstdint>
#include <stdexcept>
#include <string>

namespace lookahead::support {

enum class InputFileProblem { NotFound, NotRegular, TooLarge, Unreadable };

class InputFileError : public std::runtime_error {
 public:
  InputFileError(InputFileProblem problem, std::string path, const std::string& reason);
  InputFileProblem problem() const { return problem_; }
  const std::string& path() const { return path_; }

 private:
  InputFileProblem problem_;
  std::string path_;
};

// The default cap on one input file: 256 MiB. The environment variable
// LOOKAHEAD_MAX_INPUT_BYTES (a size with units, "1G", "512M") overrides it for every program.
inline constexpr std::uint64_t kDefaultMaxInputBytes = 256ull << 20;
std::uint64_t default_max_input_bytes();

struct InputLimits {
  std::uint64_t max_bytes = default_max_input_bytes();
};

std::string read_input_file(const std::string& path, const InputLimits& limits = {});

// Checks that `path` names a readable regular file within the cap without reading it (for
// files handed to a third-party parser that opens them itself). Throws InputFileError.
std::uint64_t check_input_file(const std::string& path, const InputLimits& limits = {});

}  // namespace lookahead::support
