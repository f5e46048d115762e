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
  ~RowIndex();
  RowIndex(const RowIndex&) = delete;
  RowIndex& operator=(const RowIndex&) = delete;

  // Opens `path` for reading rows back; returns its number for RowLocation::file.
  // @throws std::runtime_error naming the file.
  int Open(const std::filesystem::path& path);
  bool Has(long long run) const { return locations_[static_cast<size_t>(run)].file >= 0; }
  void Set(long long run, RowLocation location) { locations_[static_cast<size_t>(run)] = location; }
  // The row's text. @throws std::runtime_error if it cannot be read back.
  std::string Text(long long run) const;
  long long Count() const;

 private:
  std::vector<RowLocation> locations_;
  std::vector<int> files_;
};

// Reads a journal's valid lines into `index`; returns the byte length of the valid prefix, so
// that a torn last line can be cut off. Line by line: memory does not grow with the campaign.
off_t ScanJournal(const std::filesystem::path& path, const Campaign& campaign, RowIndex& index);

// The rows of a finished campaign's runs.csv (after its header), as far as they are valid.
void ScanRunsCsv(const std::filesystem::path& path, const Campaign& campaign, RowIndex& index);

// Appends finished rows to the journal: one write(2) per row, under a mutex.
class Journal {
 public:
  // Opens (or creates) the journal and cuts it to `valid_length` (ScanJournal's).
  // @throws std::runtime_error naming the file.
  Journal(const std::filesystem::path& path, off_t valid_length);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // @throws std::runtime_error on a failed write.
  void Append(const std::string& row);
  void Sync();

 private:
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_JOURNAL_H_
