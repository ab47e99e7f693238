#include "lookahead/support/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

namespace lookahead::support {
namespace {

void write_all(int fd, std::string_view content, const std::string& path) {
  while (!content.empty()) {
    ssize_t wrote = ::write(fd, content.data(), content.size());
    if (wrote < 0) {
      if (errno == EINTR) continue;
      throw OutputFileError(path, std::strerror(errno));
    }
    content.remove_prefix(static_cast<std::size_t>(wrote));
  }
}

void close_checked(int fd, const std::string& path) {
  if (::close(fd) != 0) throw OutputFileError(path, std::strerror(errno));
}

bool is_special_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode);
}

void write_in_place(const std::string& path, std::string_view content) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    throw OutputFileError(path, "is a directory");
  }
  int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw OutputFileError(path, std::strerror(errno));
  try {
    write_all(fd, content, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  close_checked(fd, path);
}

// Temporary "DIR/.NAME.XXXXXX": same file system as the target, so the rename is atomic.
std::string temporary_name_for(const std::string& path) {
  std::filesystem::path target(path);
  std::filesystem::path directory = target.parent_path();
  std::string name = "." + target.filename().string() + ".XXXXXX";
  return (directory.empty() ? std::filesystem::path(name) : directory / name).string();
}

void write_via_rename(const std::string& path, std::string_view content) {
  std::string temporary = temporary_name_for(path);
  std::vector<char> name(temporary.begin(), temporary.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data());
  if (fd < 0) throw OutputFileError(path, std::string("cannot create a file there: ") + std::strerror(errno));
  temporary.assign(name.data());
  try {
    write_all(fd, content, path);
    if (::fsync(fd) != 0) throw OutputFileError(path, std::strerror(errno));
    // mkstemp makes the file 0600; output files get the usual mode under the umask.
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  try {
    close_checked(fd, path);
  } catch (...) {
    ::unlink(temporary.c_str());
    throw;
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    int error = errno;
    ::unlink(temporary.c_str());
    throw OutputFileError(path, std::strerror(error));
  }
}

}  // namespace

OutputFileError::OutputFileError(std::string path, const std::string& reason)
    : std::runtime_error("cannot write " + path + ": " + reason), path_(std::move(path)) {}

void write_output_file(const std::string& path, std::string_view content) {
  if (path.empty()) throw OutputFileError("''", "empty file name");
  if (is_special_file(path)) {
    write_in_place(path, content);
  } else {
    write_via_rename(path, content);
  }
}

void finish_stdout() {
  std::cout.flush();
  bool failed = !std::cout.good();
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) failed = true;
  if (failed) {
    std::string reason = errno != 0 ? std::strerror(errno) : "write failed";
    throw OutputFileError("standard output", reason);
  }
}

}  // namespace lookahead::support
