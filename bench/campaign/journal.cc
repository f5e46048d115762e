#include "bench/campaign/journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "bench/campaign/run_row.h"
#include "bench/io/files.h"
#include "bench/io/input_error.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

std::string Crc(std::string_view text) {
  const uLong crc =
      crc32(0L, reinterpret_cast<const Bytef*>(text.data()), static_cast<uInt>(text.size()));
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%08lx", static_cast<unsigned long>(crc));
  return buffer;
}

// Whether anything (a dangling symbolic link included) is at `path`.
bool Exists(const fs::path& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0;
}

[[noreturn]] void NotAJournal(const fs::path& path, mode_t mode) {
  throw InputError(path.string(), "",
                   "expected a regular file for the campaign's journal, found " +
                       DescribeFileType(mode) + "; remove it");
}

// The journal is written to in place: a symbolic link there would make it write elsewhere.
void RefuseLink(const fs::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) NotAJournal(path, st.st_mode);
}

}  // namespace

int RowIndex::Open(const fs::path& path) {
  files_.emplace_back(path, kAnySize);
  return static_cast<int>(files_.size() - 1);
}

bool RowLines::Next(std::string* line, bool* complete) {
  while (true) {
    const size_t newline = buffer_.find('\n', start_);
    if (newline != std::string::npos) {
      line->assign(buffer_, start_, newline - start_);
      start_ = newline + 1;
      *complete = true;
      return true;
    }
    if (end_) {
      if (start_ >= buffer_.size()) return false;
      line->assign(buffer_, start_, std::string::npos);
      start_ = buffer_.size();
      *complete = false;
      return true;
    }
    buffer_.erase(0, start_);
    start_ = 0;
    char block[65536];
    const ssize_t n = ::pread(fd_, block, sizeof block, offset_);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error("cannot read a campaign file: " + Errno());
    if (n == 0) end_ = true;
    buffer_.append(block, static_cast<size_t>(n));
    offset_ += n;
  }
}

std::string RowIndex::Text(long long run) const {
  const RowLocation& at = locations_[static_cast<size_t>(run)];
  if (at.file < 0) {
    throw std::runtime_error("run " + std::to_string(run) + " has no finished row to read back");
  }
  std::string text(at.length, '\0');
  size_t done = 0;
  while (done < at.length) {
    const ssize_t n = ::pread(files_[static_cast<size_t>(at.file)].fd(), text.data() + done,
                              at.length - done, at.offset + static_cast<off_t>(done));
    if (n <= 0) throw std::runtime_error("cannot read a finished run back: " + Errno());
    done += static_cast<size_t>(n);
  }
  return text;
}

long long RowIndex::Count() const {
  return std::count_if(locations_.begin(), locations_.end(),
                       [](const RowLocation& l) { return l.file >= 0; });
}

off_t ScanJournal(const fs::path& path, const Campaign& campaign, RowIndex& index) {
  if (!Exists(path)) return 0;
  RefuseLink(path);
  const int file = index.Open(path);
  RowLines lines(index.Descriptor(file));
  std::string line;
  bool complete = false;
  off_t position = 0, valid = 0;
  while (lines.Next(&line, &complete)) {
    if (!complete) break;  // torn: the last line has no line break yet
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) break;
    const std::string_view row = std::string_view(line).substr(tab + 1);
    if (std::string_view(line).substr(0, tab) != Crc(row)) break;  // torn or corrupt
    try {
      const RunRow parsed = ParseRunRow(campaign, row);
      if (!index.Has(parsed.run)) {
        index.Set(parsed.run, {file, position + static_cast<off_t>(tab + 1), row.size()});
      }
    } catch (const std::invalid_argument&) {
      break;
    }
    position += static_cast<off_t>(line.size() + 1);
    valid = position;
  }
  return valid;
}

void ScanRunsCsv(const fs::path& path, const Campaign& campaign, RowIndex& index) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return;  // the sweep's output will refuse or replace it
  const int file = index.Open(path);
  RowLines lines(index.Descriptor(file));
  std::string line;
  bool complete = false;
  if (!lines.Next(&line, &complete) || line != RunRowHeader(campaign)) return;
  off_t position = static_cast<off_t>(line.size() + 1);
  while (lines.Next(&line, &complete) && complete) {
    try {
      const RunRow parsed = ParseRunRow(campaign, line);
      if (!index.Has(parsed.run)) index.Set(parsed.run, {file, position, line.size()});
    } catch (const std::invalid_argument&) {
      return;
    }
    position += static_cast<off_t>(line.size() + 1);
  }
}

Journal::Journal(const fs::path& path, off_t valid_length) : path_(path) {
  RefuseLink(path);
  // O_NOFOLLOW: a link planted since is not followed either. O_NONBLOCK: a FIFO's open does
  // not wait for a reader (it fails with ENXIO without one; with one, fstat refuses it).
  fd_ =
      ::open(path.c_str(),
             O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY, 0644);
  if (fd_ < 0) {
    const int error = errno;
    struct stat st {};
    if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) NotAJournal(path, st.st_mode);
    throw InputError(path.string(), "",
                     "cannot open the journal: " + std::string(std::strerror(error)));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    NotAJournal(path, st.st_mode);
  }
  if (::ftruncate(fd_, valid_length) != 0) {
    throw OutputError(path.string(), "", "cannot cut its torn last line: " + Errno());
  }
}

Journal::~Journal() { ::close(fd_); }

void Journal::Append(const std::string& row) {
  const std::string line = Crc(row) + "\t" + row + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw OutputError(path_.string(), "", "cannot append a row: " + Errno());
    done += static_cast<size_t>(n);
  }
}

// A full disk can show only here, when the data reaches it: a failure, not a lost row.
void Journal::Sync() {
  if (::fsync(fd_) != 0) throw OutputError(path_.string(), "", "cannot write: " + Errno());
}

}  // namespace eodbench
