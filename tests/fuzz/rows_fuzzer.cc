// libFuzzer target: a shard's rows.csv (DIR/shards/K-of-N/rows.csv, one runs.csv row per line,
// no header) for the small campaign of tests/bench/data: each line goes to ParseRunRow, as
// `eodbench merge` reads it (there it becomes an InputError naming the file and the run).
//
// Expected outcomes: std::invalid_argument from ParseRunRow. A crash, a sanitizer report, any
// other exception, or an accepted row that breaks a promise of run_row.h (CheckAcceptedRow) is
// a finding.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string_view>

#include "bench/campaign/run_row.h"
#include "tests/fuzz/campaign_support.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes = eodbench::fuzz::Text(data, size);
  try {
    const eodbench::Campaign& campaign = eodbench::fuzz::SmallCampaign();
    size_t start = 0;
    while (start < bytes.size()) {
      size_t end = bytes.find('\n', start);
      if (end == std::string_view::npos) end = bytes.size();
      try {
        eodbench::fuzz::CheckAcceptedRow(
            campaign, eodbench::ParseRunRow(campaign, bytes.substr(start, end - start)));
      } catch (const std::invalid_argument&) {
        // expected: not a row of this campaign
      }
      start = end + 1;
    }
  } catch (const std::exception& e) {
    eodbench::fuzz::UnexpectedException(e);
  }
  return 0;
}
