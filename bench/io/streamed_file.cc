#include "bench/io/streamed_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "bench/io/files.h"
#include "bench/io/input_error.h"

namespace eodbench {

StreamedFile::StreamedFile(std::filesystem::path path) : path_(std::move(path)) {
  const std::filesystem::path folder =
      path_.has_parent_path() ? path_.parent_path() : std::filesystem::path(".");
  fd_ = CreateTemporaryFile(folder, &temporary_);
  if (fd_ < 0) throw OutputError(path_.string(), "", "cannot create: " + Errno());
  guard_.Register(temporary_.c_str(), RegisteredTemporary::Kind::kFile);
  ::fchmod(fd_, NewFileMode());
}

StreamedFile::~StreamedFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(temporary_.c_str());
  }
}

void StreamedFile::Write(std::string_view text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw OutputError(path_.string(), "", "cannot write: " + Errno());
    done += static_cast<size_t>(n);
  }
}

void StreamedFile::Commit() {
  const bool ok = ::fsync(fd_) == 0;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!ok || !closed || ::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const std::string reason = Errno();
    ::unlink(temporary_.c_str());
    throw OutputError(path_.string(), "", "cannot write: " + reason);
  }
}

}  // namespace eodbench
