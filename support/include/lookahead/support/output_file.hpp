#pragma once
// Writing output: to a temporary file beside the target, flushed and checked, then renamed,
// so a reader never sees a half-written file and a full disk is an error, never a silent
// success. A target that exists and is not a regular file (/dev/stdout, /dev/full, a FIFO) is
// written in place, every write checked. Throws OutputFileError naming the file and the cause.
//
//   lookahead::support::write_output_file("sas_plan", plan_text);
//   lookahead::support::finish_stdout();  // at the end of main: stdout flushed and checked
//
// Exceptions: write_output_file and finish_stdout throw OutputFileError.

#include <stdexcept>
#include <string>
#include <string_view>

namespace lookahead::support {

class OutputFileError : public std::runtime_error {
 public:
  OutputFileError(std::string path, const std::string& reason);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void write_output_file(const std::string& path, std::string_view content);

// Flushes std::cout and C stdout; throws OutputFileError("standard output", ...) when either
// failed at any point (for example stdout redirected to /dev/full).
void finish_stdout();

}  // namespace lookahead::support
