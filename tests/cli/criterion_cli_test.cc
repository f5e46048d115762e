// A campaign's "criterion" that is none of the documented values: exit 2 before anything runs,
// one line naming the campaign file and the field, nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

TEST(CampaignCriterionCli, AnUnknownCriterionIsExit2NamingTheFileAndTheField) {
  const fs::path dir = testing::ScratchFolder("criterion_cli");
  const fs::path campaign = testing::WriteText(
      dir / "c.json", std::string(R"({"scenarios": [")") + build_paths::SourceDir() +
                          R"(/scenarios/exp2.json"], "controllers": ["pid"], "samples": 1, )"
                          R"("seed": 1, "set": {"/duration": 1}, "criterion": "elbow"})");
  const testing::Outcome r =
      Eodbench("sweep --campaign " + campaign.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(campaign.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("criterion"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"elbow\""), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eodbench
