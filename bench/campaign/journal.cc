#include "bench/campaign/journal.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "bench/campaign/run_row.h"
#include "bench/io/files.h"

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

}  // namespace

RowIndex::~RowIndex() {
  for (int fd : files_) ::close(fd);
}

int RowIndex::Open(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot open: " + Errno());
  files_.push_back(fd);
  return static_cast<int>(files_.size() - 1);
}

std::string RowIndex::Text(long long run) const {
  const RowLocation& at = locations_[static_cast<size_t>(run)];
  if (at.file < 0) {
    throw std::runtime_error("run " + std::to_string(run) + " has no finished row to read back");
  }
  std::string text(at.length, '\0');
  size_t done = 0;
  while (done < at.length) {
    const ssize_t n = ::pread(files_[at.file], text.data() + done, at.length - done,
                              at.offset + static_cast<off_t>(done));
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
  std::error_code ec;
  if (!fs::exists(path, ec)) return 0;
  const int file = index.Open(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  off_t position = 0, valid = 0;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // torn: the last line has no line break yet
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
  if (!fs::is_regular_file(path, ec)) return;
  const int file = index.Open(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != RunRowHeader(campaign)) return;
  off_t position = static_cast<off_t>(line.size() + 1);
  while (std::getline(in, line) && !in.eof()) {
    try {
      const RunRow parsed = ParseRunRow(campaign, line);
      if (!index.Has(parsed.run)) index.Set(parsed.run, {file, position, line.size()});
    } catch (const std::invalid_argument&) {
      return;
    }
    position += static_cast<off_t>(line.size() + 1);
  }
}

Journal::Journal(const fs::path& path, off_t valid_length) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open: " + Errno());
  if (::ftruncate(fd_, valid_length) != 0) {
    throw std::runtime_error(path.string() + ": cannot cut its torn last line: " + Errno());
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
    if (n < 0) throw std::runtime_error("cannot append to the journal: " + Errno());
    done += static_cast<size_t>(n);
  }
}

void Journal::Sync() { ::fsync(fd_); }

}  // namespace eodbench
