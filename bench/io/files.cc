#include "bench/io/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "bench/io/format.h"
#include "bench/io/input_error.h"

namespace eodbench {
namespace {

std::string TooLarge(std::uintmax_t size, std::uintmax_t max_bytes) {
  return "expected a file of at most " + FormatBytes(static_cast<double>(max_bytes)) +
         " (the input size cap), this one is " + FormatBytes(static_cast<double>(size));
}

// An InputError for a stat() or open() that failed with `error`.
[[noreturn]] void Unreachable(const std::filesystem::path& path, int error, std::string_view what) {
  switch (error) {
    case ENOENT:
      throw InputError(path.string(), "", "no such " + std::string(what));
    case ENOTDIR:
      throw InputError(path.string(), "",
                       "no such " + std::string(what) + " (a folder on its path is a file)");
    case ENAMETOOLONG:
      throw InputError(path.string(), "", "the name is too long");
    case ELOOP:
      throw InputError(path.string(), "", "too many levels of symbolic links");
    default:
      throw InputError(path.string(), "", std::string("cannot read: ") + std::strerror(error));
  }
}

bool g_stdout_was_closed = false;

}  // namespace

std::string DescribeFileType(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "a special file";
}

void CheckInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                    std::string_view what) {
  if (path.empty()) throw InputError("", "", "expected a file name, got an empty one");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) Unreachable(path, errno, what);
  if (S_ISDIR(st.st_mode)) throw InputError(path.string(), "", "expected a file, found a folder");
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path.string(), "",
                     "expected a regular file, found " + DescribeFileType(st.st_mode) +
                         " (inputs are read from regular files only)");
  }
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    throw InputError(path.string(), "",
                     TooLarge(static_cast<std::uintmax_t>(st.st_size), max_bytes));
  }
  if (::access(path.c_str(), R_OK) != 0) {
    throw InputError(path.string(), "", std::string("cannot read: ") + std::strerror(errno));
  }
}

InputFile::InputFile(const std::filesystem::path& path, std::uintmax_t max_bytes,
                     std::string_view what) {
  CheckInputFile(path, max_bytes, what);
  // O_NONBLOCK: if the name now points at a FIFO, open returns at once and fstat refuses it.
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0) Unreachable(path, errno, what);
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path.string(), "",
                     "expected a regular file, found " + DescribeFileType(st.st_mode));
  }
  size_ = static_cast<std::uintmax_t>(st.st_size);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

InputFile::InputFile(InputFile&& other) noexcept : fd_(other.fd_), size_(other.size_) {
  other.fd_ = -1;
}

std::string ReadTextFile(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  const InputFile file(path, max_bytes);
  std::string contents;
  contents.reserve(static_cast<size_t>(file.size()));
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(file.fd(), buffer, sizeof(buffer));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path.string(), "", std::string("cannot read: ") + std::strerror(errno));
    }
    if (n == 0) break;
    if (contents.size() + static_cast<size_t>(n) > max_bytes) {
      throw InputError(path.string(), "",
                       TooLarge(contents.size() + static_cast<size_t>(n), max_bytes));
    }
    contents.append(buffer, static_cast<size_t>(n));
  }
  if (contents.empty()) throw InputError(path.string(), "", "the file is empty");
  return contents;
}

std::optional<FileId> IdentifyFile(const std::filesystem::path& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileId{st.st_dev, st.st_ino};
}

void ReserveStandardDescriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    // open() returns the lowest free descriptor, which is `fd`.
    const int opened = ::open("/dev/null", O_RDONLY);
    if (opened >= 0 && opened != fd) ::close(opened);
    if (fd == STDOUT_FILENO) g_stdout_was_closed = true;
  }
}

void FlushStdout() {
  errno = 0;
  std::cout.flush();
  const bool lost = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (lost) {
    const int error = errno;
    std::cout.clear();
    std::clearerr(stdout);
    const std::string reason =
        g_stdout_was_closed ? "it is closed"
        : error != 0        ? std::strerror(error)
                            : "output lost (a full disk or device, or a reader that went away)";
    throw OutputError("stdout", "", "cannot write: " + reason);
  }
}

}  // namespace eodbench
