#ifndef EODBENCH_TESTS_FUZZ_CAMPAIGN_SUPPORT_H_
#define EODBENCH_TESTS_FUZZ_CAMPAIGN_SUPPORT_H_

// What the campaign-folder fuzz targets share: a scratch folder laid out like the repository
// (campaigns/ beside links to its scenarios/ and models/, so that a campaign's
// "../scenarios/exp2.json" resolves as in campaigns/*.json), bytes written to a file in it, and
// the committed small campaign whose rows the journal and rows targets read.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "bench/campaign/campaign.h"
#include "bench/campaign/run_row.h"
#include "tests/fuzz/fuzz_support.h"

namespace eodbench::fuzz {

// The scratch folder, made on first use and removed when the process exits.
inline const std::filesystem::path& ScratchRoot() {
  static const std::filesystem::path root = [] {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("eodbench-fuzz-campaign-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "campaigns");
    fs::create_directory_symlink(fs::path(EODBENCH_SOURCE_DIR) / "scenarios", dir / "scenarios");
    fs::create_directory_symlink(fs::path(EODBENCH_SOURCE_DIR) / "models", dir / "models");
    static const std::string kept = dir.string();
    std::atexit([] { std::filesystem::remove_all(kept); });
    return dir;
  }();
  return root;
}

// Writes `bytes` to ScratchRoot()/campaigns/<name> (replacing it) and returns its path.
inline std::filesystem::path WriteScratch(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = ScratchRoot() / "campaigns" / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
  return path;
}

// tests/bench/data/small_campaign.json, read once: 2 scenarios x 2 controllers x 5 samples.
inline const Campaign& SmallCampaign() {
  static const Campaign campaign = ReadCampaign(std::filesystem::path(EODBENCH_SOURCE_DIR) /
                                                "tests/bench/data/small_campaign.json");
  return campaign;
}

// The promises of run_row.h for a row ParseRunRow accepted: a run of the campaign whose
// sample, scenario and controller are the run's, one value per varied pointer, a column of
// every metric, and a line that FormatRunRow writes back as a row of the same run.
inline void CheckAcceptedRow(const Campaign& campaign, const RunRow& row) {
  const long long scenarios = static_cast<long long>(campaign.scenarios.size());
  const long long controllers = static_cast<long long>(campaign.controllers.size());
  if (row.run < 0 || row.run >= campaign.Runs()) Finding("accepted a run outside the campaign");
  if ((row.sample * scenarios + static_cast<long long>(row.scenario)) * controllers +
          static_cast<long long>(row.controller) !=
      row.run)
    Finding("accepted a row whose sample, scenario or controller is not its run's");
  if (row.values.size() != campaign.vary.size()) Finding("a value missing for a varied pointer");
  if (row.metrics.size() != RunRowMetrics().size() || row.tool.size() != RunRowToolMetrics().size())
    Finding("a metric column missing");
  const RunRow again = ParseRunRow(campaign, FormatRunRow(campaign, row));
  if (again.run != row.run || again.status != row.status || again.failed != row.failed)
    Finding("FormatRunRow does not write the accepted row back");
}

}  // namespace eodbench::fuzz

#endif  // EODBENCH_TESTS_FUZZ_CAMPAIGN_SUPPORT_H_
