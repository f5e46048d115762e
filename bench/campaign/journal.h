#ifndef EODBENCH_BENCH_CAMPAIGN_JOURNAL_H_
#define EODBENCH_BENCH_CAMPAIGN_JOURNAL_H_

// Where a sweep keeps its finished rows: the journal it appends to as runs finish (one line
// per row, "crc32<TAB>row", so that a line torn by a kill is found and cut), and an index of
// where every finished run's row is, in the journal or a finished runs.csv, read back by
// position so that memory does not grow with the campaign.

#include <sys/types.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "bench/campaign/campaign.h"
#include "bench/io/files.h"

namespace eodbench {

// Where each finished row's text is: a file and a byte range.
struct RowLocation {
  int file = -1;
  off_t offset = 0;
  size_t length = 0;
};

// Files opened for reading rows back, and the location of every run.
class RowIndex {
 public:
  explicit RowIndex(long long runs) : locations_(static_cast<size_t>(runs)) {}
  RowIndex(const RowIndex&) = delete;
  RowIndex& operator=(const RowIndex&) = delete;

  // Opens `path` for reading rows back, as an input (InputFile: a regular file, never a FIFO
  // that would block); returns its number for RowLocation::file. @throws InputError naming it.
  int Open(const std::filesystem::path& path);
  // The descriptor of file number `file`, to scan its lines (RowLines).
  int Descriptor(int file) const { return files_[static_cast<size_t>(file)].fd(); }
  bool Has(long long run) const { return locations_[static_cast<size_t>(run)].file >= 0; }
  void Set(long long run, RowLocation location) { locations_[static_cast<size_t>(run)] = location; }
  // The row's text. @throws std::runtime_error if it cannot be read back.
  std::string Text(long long run) const;
  long long Count() const;

 private:
  std::vector<RowLocation> locations_;
  std::vector<InputFile> files_;
};

// The lines of an open file, from its start, read in blocks: memory does not grow with it.
class RowLines {
 public:
  explicit RowLines(int fd) : fd_(fd) {}
  // The next line without its line break; `complete` says whether it had one (a torn last
  // line has not). False at the end. @throws std::runtime_error if reading fails.
  bool Next(std::string* line, bool* complete);

 private:
  int fd_;
  off_t offset_ = 0;
  std::string buffer_;
  size_t start_ = 0;
  bool end_ = false;
};

// Reads a journal's valid lines into `index`; returns the byte length of the valid prefix, so
// that a torn last line can be cut off. Line by line: memory does not grow with the campaign.
// Nothing at `path`: no rows. Anything there but a regular file (a FIFO, a folder, a symbolic
// link, a device): InputError naming it.
off_t ScanJournal(const std::filesystem::path& path, const Campaign& campaign, RowIndex& index);

// The rows of a finished campaign's runs.csv (after its header), as far as they are valid.
// Anything but a regular file at `path` (nothing, a folder, a FIFO): no rows, and nothing is
// opened; a regular file is opened as an input (RowIndex::Open), so it cannot block either.
void ScanRunsCsv(const std::filesystem::path& path, const Campaign& campaign, RowIndex& index);

// Appends finished rows to the journal: one write(2) per row, under a mutex.
class Journal {
 public:
  // Opens (or creates) the journal and cuts it to `valid_length` (ScanJournal's).
  // @throws InputError naming the file if it is not a regular file (a FIFO, a folder, a
  //   symbolic link, a device: never followed, never blocked on) or cannot be opened.
  Journal(const std::filesystem::path& path, off_t valid_length);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // @throws OutputError naming the journal on a failed write (a full disk: exit 2).
  void Append(const std::string& row);
  // Flushes the journal to disk; OutputError naming it if that fails.
  void Sync();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_JOURNAL_H_
