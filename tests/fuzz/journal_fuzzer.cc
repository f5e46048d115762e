// libFuzzer target: a sweep's journal (DIR/journal.tsv, lines "CRC-32 <TAB> row") for the small
// campaign of tests/bench/data. The bytes are written to a file and read by ScanJournal, as a
// resumed sweep does; and each line's row (after its first tab) goes to ParseRunRow directly,
// so that rows whose CRC a fuzzer would rarely get right are parsed too.
//
// Expected outcomes: a line dropped (ScanJournal stops at the first torn or corrupt one),
// std::invalid_argument from ParseRunRow. A crash, a sanitizer report, any other exception, a
// valid prefix that does not end a line or runs past the file, or an accepted row that breaks
// a promise of run_row.h (CheckAcceptedRow) is a finding.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bench/campaign/journal.h"
#include "bench/campaign/run_row.h"
#include "bench/io/input_error.h"
#include "tests/fuzz/campaign_support.h"
#include "tests/fuzz/fuzz_support.h"

namespace eodbench {
namespace {

using fuzz::Finding;

void CheckScan(const Campaign& campaign, std::string_view bytes) {
  const std::filesystem::path path = fuzz::WriteScratch("journal.tsv", bytes);
  RowIndex index(campaign.Runs());
  const off_t valid = ScanJournal(path, campaign, index);
  if (valid < 0 || static_cast<size_t>(valid) > bytes.size()) Finding("valid prefix out of range");
  if (valid > 0 && bytes[static_cast<size_t>(valid) - 1] != '\n')
    Finding("the valid prefix does not end a line");
  for (long long r = 0; r < campaign.Runs(); ++r) {
    if (!index.Has(r)) continue;
    const RunRow row = ParseRunRow(campaign, index.Text(r));
    if (row.run != r) Finding("the index holds another run's row");
    fuzz::CheckAcceptedRow(campaign, row);
  }
}

void CheckRows(const Campaign& campaign, std::string_view bytes) {
  size_t start = 0;
  while (start < bytes.size()) {
    size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view line = bytes.substr(start, end - start);
    if (const size_t tab = line.find('\t'); tab != std::string_view::npos) {
      try {
        fuzz::CheckAcceptedRow(campaign, ParseRunRow(campaign, line.substr(tab + 1)));
      } catch (const std::invalid_argument&) {
        // expected: not a row of this campaign
      }
    }
    start = end + 1;
  }
}

}  // namespace
}  // namespace eodbench

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes = eodbench::fuzz::Text(data, size);
  try {
    const eodbench::Campaign& campaign = eodbench::fuzz::SmallCampaign();
    eodbench::CheckScan(campaign, bytes);
    eodbench::CheckRows(campaign, bytes);
  } catch (const std::exception& e) {
    eodbench::fuzz::UnexpectedException(e);
  }
  return 0;
}
