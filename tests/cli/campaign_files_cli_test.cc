// An installed eodbench (the binary in <prefix>/bin beside <prefix>/share/eodbench, as `cmake
// --install` lays them out) loads a copy of one of its campaigns made anywhere: the copy's
// "../scenarios/..." is found in the data folder (campaigns/README.md, "Files a campaign names").
// A name found nowhere is refused naming every place tried, the install's data folder first.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Outcome;

// Copies `from` to `to` as `cmake --install` does: every file but the READMEs.
void Install(const fs::path& from, const fs::path& to) {
  for (const auto& entry : fs::recursive_directory_iterator(from)) {
    const fs::path target = to / fs::relative(entry.path(), from);
    if (entry.is_directory()) {
      fs::create_directories(target);
    } else if (entry.path().filename() != "README.md") {
      fs::create_directories(target.parent_path());
      fs::copy_file(entry.path(), target);
    }
  }
}

TEST(CampaignFilesCli, ACopyOfAnInstalledCampaignLoadsFromAnyFolder) {
  const fs::path root = testing::ScratchFolder("campaign_copy");
  const fs::path prefix = root / "prefix";
  const fs::path data = prefix / "share" / "eodbench";
  fs::create_directories(prefix / "bin");
  fs::copy_file(build_paths::EodbenchBinary(), prefix / "bin" / "eodbench");
  for (const char* folder : {"models", "scenarios", "campaigns"}) {
    Install(fs::path(build_paths::SourceDir()) / folder, data / folder);
  }
  const fs::path mine = root / "mine";
  fs::create_directories(mine);
  for (const char* campaign : {"real-arm.json", "real-arm-prior.json", "payload.json"}) {
    fs::copy_file(data / "campaigns" / campaign, mine / campaign);
  }
  testing::WriteText(mine / "a-file", "not a folder\n");
  const auto installed = [&](const std::string& arguments) {
    return testing::Shell("cd " + mine.string() + " && /usr/bin/timeout -k 5 120 " +
                          (prefix / "bin" / "eodbench").string() + " 2>&1 < /dev/null " +
                          arguments);
  };
  // Each is read and checked whole, then stopped at its output (--out is a file).
  for (const char* campaign : {"real-arm.json", "real-arm-prior.json", "payload.json"}) {
    SCOPED_TRACE(campaign);
    const Outcome r = installed("sweep --campaign " + std::string(campaign) + " --out a-file");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("a-file: --out: expected a folder, found a file"), std::string::npos)
        << r.output;
  }
  // Found nowhere: beside the copy, then the install's data folder first of eodbench's.
  testing::WriteText(mine / "typo.json",
                     "{\"scenarios\": [\"../scenarios/exp9.json\"], \"controllers\": [\"pid\"], "
                     "\"samples\": 1, \"seed\": 1}");
  const Outcome r = installed("sweep --campaign typo.json --out out");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("typo.json: scenarios[0]: no scenario file '../scenarios/exp9.json': "
                          "not at ../scenarios/exp9.json (beside the campaign) nor in eodbench's "
                          "data folder at " +
                          (data / "scenarios/exp9.json").string()),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(mine / "out"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace eodbench
