// bench/campaign/campaign.h: the files a campaign names. Scenarios and parameter files are found
// beside the campaign, else in eodbench's data folder (campaigns/README.md, "Files a campaign
// names"); a controller's "params_file" is read, checked against its law and covered by the
// campaign's identity; a copy of an installed campaign loads as the original does.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/campaign/campaign.h"
#include "bench/campaign/results_folder.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/sha256.h"
#include "bench/runner/prepared_scenario.h"
#include "bench/runner/provenance.h"
#include "bench/runner/run_plan.h"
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
  fs::path CampaignWithFile(const std::string& law, const std::string& params_file) const {
    return CampaignWith(
        {"pid", {{"name", law}, {"label", law + "-file"}, {"params_file", params_file}}});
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

TEST_F(CampaignFilesTest, AParameterFileIsWhatTheRunsUseAndPartOfTheIdentity) {
  const fs::path params = Write("mine/pid.json", R"({"$description": "soft", "kp": 123})");
  const fs::path file = CampaignWithFile("pid", "pid.json");
  const Campaign campaign = ReadCampaign(file);
  const CampaignController& c = campaign.controllers[1];
  EXPECT_EQ(c.label, "pid-file");
  EXPECT_EQ(c.params_file, params);
  EXPECT_EQ(c.parameters, ReadJsonFile(params));
  const CampaignScenario& exp2 = campaign.scenarios[0];
  const PreparedScenario prepared =
      PrepareScenario(ParseScenario(exp2.source, exp2.path.string(), exp2.path.parent_path()));
  const RunPlan defaults =
      MakeRunPlan(prepared, CampaignRequest(campaign, campaign.controllers[0]));
  const RunPlan from_file = MakeRunPlan(prepared, CampaignRequest(campaign, c));
  for (const RunPlan* plan : {&defaults, &from_file}) {
    for (const Parameter& p : plan->parameters) {
      if (p.name != "kp") continue;
      if (plan == &from_file) {
        EXPECT_EQ(p.value, std::vector<double>{123.0});
      } else {
        EXPECT_NE(p.value, std::vector<double>{123.0});
      }
    }
  }
  const std::string what = "params file " + ShownPath(params) + " (controller 'pid-file')";
  bool found = false;
  for (const auto& [entry, digest] : campaign.identity) {
    if (entry != what) continue;
    found = true;
    EXPECT_EQ(digest, Sha256Hex(ReadJsonFile(params).dump()));
  }
  EXPECT_TRUE(found) << what;

  // Reformatted, the same campaign; a value changed, another, and a folder of the first refuses
  // it naming the file and the controller.
  Write("mine/pid.json", "{\n  \"kp\": 123,\n  \"$description\": \"soft\"\n}\n");
  EXPECT_EQ(ReadCampaign(file).hash, campaign.hash);
  Write("mine/pid.json", R"({"$description": "soft", "kp": 124})");
  const Campaign edited = ReadCampaign(file);
  EXPECT_NE(edited.hash, campaign.hash);
  const fs::path out = folder() / "out";
  fs::create_directories(out);
  WriteMeta(out, campaign);
  const std::string refused = MessageOf<InputError>([&] { ClaimFolder(out, edited); });
  EXPECT_NE(refused.find("this folder holds the results of another build of c.json: " + what +
                         " changed ("),
            std::string::npos)
      << refused;
  EXPECT_NE(refused.find("use another --out, or restore what changed"), std::string::npos)
      << refused;
}

TEST_F(CampaignFilesTest, AParameterFileIsLookedUpAsScenariosAre) {
  // Not beside the campaign: the data folder's (here the checkout's parameter sets).
  const Campaign campaign =
      ReadCampaign(CampaignWithFile("pid", "scenarios/params/pid-paper.json"));
  EXPECT_EQ(campaign.controllers[1].params_file, Data() / "scenarios/params/pid-paper.json");
  EXPECT_EQ(campaign.controllers[1].parameters,
            ReadJsonFile(Source() / "scenarios/params/pid-paper.json"));
}

// Every refusal names the campaign file, the entry's field and the parameter file.
TEST_F(CampaignFilesTest, ABadParameterFileIsRefusedNamingTheCampaignTheFieldAndTheFile) {
  const std::string field = ": controllers[1].params_file: ";
  struct Case {
    std::string law;
    std::string text;  // of mine/p.json
    std::string says;  // after "<campaign>: controllers[1].params_file: <mine/p.json>"
  };
  const fs::path p = Mine() / "p.json";
  const Case cases[] = {
      {"pid", "{\"kp\": ", ": "},  // malformed
      {"pid", "[1, 2]", " (parameters of 'pid'): top level: expected an object"},
      {"pid", "{\"kq\": 1}",
       " (parameters of 'pid'): kq: unknown parameter; known parameters are: "},
      {"rcsmc", "{\"kp\": 1}", " (parameters of 'rcsmc'): kp: unknown parameter"},  // pid's file
      {"pid", "{\"kp\": -1}", " (parameters of 'pid'): kp: "},                      // out of range
      {"pid", "{\"kp\": [1, 2]}", " (parameters of 'pid'): kp: expected"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    Write("mine/p.json", c.text);
    const fs::path file = CampaignWithFile(c.law, "p.json");
    const std::string message = Refusal(file);
    EXPECT_TRUE(message.starts_with(file.string() + field + p.string() + c.says)) << message;
  }
  // Missing: both places tried.
  const fs::path file = CampaignWithFile("pid", "none.json");
  EXPECT_TRUE(Refusal(file).starts_with(
      file.string() + field + "no parameter file 'none.json': not at " +
      (Mine() / "none.json").string() + " (beside the campaign) nor in eodbench's data folder at " +
      (Data() / "none.json").string()))
      << Refusal(file);
  // Not a path, both "params" and "params_file", a law without parameters.
  Write("mine/p.json", "{\"kp\": 1}");
  for (const auto& [entry, says] : std::vector<std::pair<nlohmann::json, std::string>>{
           {{{"name", "pid"}, {"params_file", 3}}, "expected the path of a parameter file"},
           {{{"name", "pid"}, {"params_file", "p.json"}, {"params", {{"kp", 1}}}},
            "give the parameters in \"params\" or in a \"params_file\", not both"},
           {{{"name", "replay"}, {"params_file", "p.json"}}, "the replay controller has no "}}) {
    SCOPED_TRACE(entry.dump());
    const fs::path bad = CampaignWith({"pid", entry});
    const std::string message = Refusal(bad);
    EXPECT_TRUE(message.starts_with(bad.string() + field)) << message;
    EXPECT_NE(message.find(says), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace eodbench
