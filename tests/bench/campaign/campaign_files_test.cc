// bench/campaign/campaign.h: the files a campaign names. Scenarios are found beside the campaign,
// else in eodbench's data folder (campaigns/README.md, "Files a campaign names"); a copy of an
// installed campaign loads as the original does.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/campaign/campaign.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "tests/bench/scratch_folder.h"
#include "tests/build_paths.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::MessageOf;

fs::path Source() { return build_paths::SourceDir(); }

// Copies `from` (a folder of the checkout) to `to` as `cmake --install` does: every file but the
// READMEs.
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

// A data folder (data/, named by $EODBENCH_DATA_DIR, holding the checkout's models/ and
// scenarios/ as an install does) and a folder of one's own (mine/) for the campaigns.
class CampaignFilesTest : public testing::ScratchFolder {
 protected:
  void SetUp() override {
    testing::ScratchFolder::SetUp();
    Install(Source() / "models", Data() / "models");
    Install(Source() / "scenarios", Data() / "scenarios");
    fs::create_directories(Mine());
    ASSERT_EQ(::setenv("EODBENCH_DATA_DIR", Data().c_str(), 1), 0);
  }
  void TearDown() override {
    ::unsetenv("EODBENCH_DATA_DIR");
    testing::ScratchFolder::TearDown();
  }
  fs::path Data() const { return folder() / "data"; }
  fs::path Mine() const { return folder() / "mine"; }

  // mine/c.json: exp2 shortened to half a second, with `controllers` (a JSON array).
  fs::path CampaignWith(const nlohmann::json& controllers,
                        const std::string& scenario = "scenarios/exp2.json") const {
    const nlohmann::json campaign = {
        {"scenarios", {scenario}},
        {"controllers", controllers},
        {"samples", 1},
        {"seed", 1},
        {"set", {{"/duration", 0.5}, {"/reference/table", {{{"t", 0}, {"q", {100, 130, 100}}}}}}}};
    return Write("mine/c.json", campaign.dump(2));
  }
  // The message of ReadCampaign's InputError for `campaign`.
  static std::string Refusal(const fs::path& campaign) {
    return MessageOf<InputError>([&] { ReadCampaign(campaign); });
  }
};

TEST_F(CampaignFilesTest, AScenarioBesideTheCampaignComesBeforeTheDataFolder) {
  nlohmann::json beside = ReadJsonFile(Source() / "scenarios/exp2.json");
  beside["description"] = "the one beside the campaign";
  fs::create_directories(Mine() / "scenarios");
  Write("mine/scenarios/exp2.json", beside.dump());
  Install(Source() / "models", Mine() / "models");  // its "../models/eod3.xml"
  const fs::path file = CampaignWith({"pid"});
  Campaign campaign = ReadCampaign(file);
  EXPECT_EQ(campaign.scenarios[0].path, Mine() / "scenarios/exp2.json");
  EXPECT_EQ(campaign.scenarios[0].source["description"], "the one beside the campaign");

  // Gone from beside the campaign: the data folder's.
  fs::remove(Mine() / "scenarios/exp2.json");
  campaign = ReadCampaign(file);
  EXPECT_EQ(campaign.scenarios[0].path, Data() / "scenarios/exp2.json");
  EXPECT_EQ(campaign.scenarios[0].source, ReadJsonFile(Source() / "scenarios/exp2.json"));
  EXPECT_EQ(campaign.identity[2].first, "scenario scenarios/exp2.json");
}

TEST_F(CampaignFilesTest, AScenarioInNeitherPlaceIsRefusedNamingBoth) {
  const fs::path file = CampaignWith({"pid"}, "scenarios/exp9.json");
  const std::string message = Refusal(file);
  EXPECT_TRUE(message.starts_with(
      file.string() + ": scenarios[0]: no scenario file 'scenarios/exp9.json': not at " +
      (Mine() / "scenarios/exp9.json").string() +
      " (beside the campaign) nor in eodbench's data folder at " +
      (Data() / "scenarios/exp9.json").string()))
      << message;
}

// What an installed campaign copied elsewhere does: its "../scenarios/real-arm/exp2.json" is found
// in the data folder (from its campaigns/, where the original is), and it simulates what the
// original simulates.
TEST_F(CampaignFilesTest, ACopyOfAnInstalledCampaignLoadsAsTheOriginal) {
  Install(Source() / "campaigns", Data() / "campaigns");
  const fs::path original = Data() / "campaigns/real-arm.json";
  const fs::path copy = Mine() / "real-arm.json";
  fs::copy_file(original, copy);
  const Campaign a = ReadCampaign(original);
  const Campaign b = ReadCampaign(copy);
  ASSERT_EQ(b.scenarios.size(), 1u);
  EXPECT_EQ(b.scenarios[0].path.lexically_normal(), Data() / "scenarios/real-arm/exp2.json");
  EXPECT_EQ(a.scenarios[0].path.lexically_normal(), b.scenarios[0].path.lexically_normal());
  EXPECT_EQ(a.scenario_hashes, b.scenario_hashes);
  // The same entries but the campaign file's own (another file, another path).
  ASSERT_EQ(a.identity.size(), b.identity.size());
  for (size_t k = 0; k < a.identity.size(); ++k) {
    if (a.identity[k].first.starts_with("campaign file ")) {
      EXPECT_EQ(a.identity[k].first, "campaign file campaigns/real-arm.json");
      EXPECT_EQ(b.identity[k].first, "campaign file " + copy.string());
      EXPECT_EQ(a.identity[k].second, b.identity[k].second);
    } else {
      EXPECT_EQ(a.identity[k], b.identity[k]);
    }
  }
}

}  // namespace
}  // namespace eodbench
