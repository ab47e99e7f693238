#include "lookahead/support/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "lookahead/support/option_values.hpp"

namespace lookahead::support {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string size_text(std::uint64_t bytes) {
  return std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every path out of the reader.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

// O_NONBLOCK: opening a FIFO must not wait for a writer; the type check follows at once.
int open_for_reading(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    int error = errno;
    InputFileProblem problem =
        error == ENOENT || error == ENOTDIR ? InputFileProblem::NotFound : InputFileProblem::Unreadable;
    throw InputFileError(problem, path, std::strerror(error));
  }
  return fd;
}

std::uint64_t checked_size(int fd, const std::string& path, const InputLimits& limits) {
  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    throw InputFileError(InputFileProblem::Unreadable, path, std::strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) {
    throw InputFileError(InputFileProblem::NotRegular, path,
                         "not a regular file (" + kind_of(info.st_mode) + ")");
  }
  auto size = static_cast<std::uint64_t>(info.st_size);
  if (size > limits.max_bytes) {
    throw InputFileError(InputFileProblem::TooLarge, path,
                         "file too large: " + size_text(size) + ", the limit is " +
                             size_text(limits.max_bytes) + " (LOOKAHEAD_MAX_INPUT_BYTES)");
  }
  return size;
}

}  // namespace

InputFileError::InputFileError(InputFileProblem problem, std::string path, const std::string& reason)
    : std::runtime_error(path + ": " + reason), problem_(problem), path_(std::move(path)) {}

std::uint64_t default_max_input_bytes() {
  const char* text = std::getenv("LOOKAHEAD_MAX_INPUT_BYTES");
  if (text == nullptr || *text == '\0') return kDefaultMaxInputBytes;
  return parse_memory_bytes(text, "LOOKAHEAD_MAX_INPUT_BYTES");
}

std::uint64_t check_input_file(const std::string& path, const InputLimits& limits) {
  FileDescriptor fd(open_for_reading(path));
  return checked_size(fd.get(), path, limits);
}

std::string read_input_file(const std::string& path, const InputLimits& limits) {
  FileDescriptor fd(open_for_reading(path));
  std::uint64_t size = checked_size(fd.get(), path, limits);
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  for (;;) {
    ssize_t got = ::read(fd.get(), buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw InputFileError(InputFileProblem::Unreadable, path, std::strerror(errno));
    }
    if (got == 0) break;
    // A file that grows while it is read is still held to the cap.
    if (text.size() + static_cast<std::uint64_t>(got) > limits.max_bytes) {
      throw InputFileError(InputFileProblem::TooLarge, path,
                           "file too large: more than " + size_text(limits.max_bytes) +
                               " (LOOKAHEAD_MAX_INPUT_BYTES)");
    }
    text.append(buffer, static_cast<std::size_t>(got));
  }
  return text;
}

}  // namespace lookahead::support
