// What a result names as its origin, and a campaign folder bound to everything its runs read:
// the campaign file, its scenario, the model and a file the model includes, the plugin library.
// Each is changed in turn under a finished folder, and the same sweep must then be refused
// (exit 2, naming what changed, the folder untouched), and accepted again once it is restored.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::Outcome;
using testing::RepoScenario;
using testing::ScratchFolder;
using testing::Shell;

const std::string kPlugin = EODBENCH_EXAMPLE_PLUGIN;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// Every file under `folder` with its bytes: what "nothing was written" is checked against.
std::map<std::string, std::string> Snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().filename() != ".lock") {
      files[fs::relative(entry.path(), folder).string()] = Read(entry.path());
    }
  }
  return files;
}

// SHA-256 by coreutils, not by eodbench's own code.
std::string Sha256Sum(const fs::path& file) {
  return Shell("sha256sum '" + file.string() + "'").output.substr(0, 64);
}

class ProvenanceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = ScratchFolder("provenance");
    // A model that includes a second file, beside a copy of exp2 that uses it.
    std::string model = Read(fs::path(build_paths::SourceDir()) / "models/eod3.xml");
    const size_t open = model.find("<mujoco model=\"eod3\">");
    ASSERT_NE(open, std::string::npos);
    model.insert(model.find('\n', open) + 1, "  <include file=\"extra.xml\"/>\n");
    Write(root_ / "models/eod3.xml", model);
    Write(Extra(), ExtraWith(1));
    Write(root_ / "scenarios/exp2.json", Read(RepoScenario("exp2")));
    Write(Campaign(), CampaignWith("provenance test"));
    fs::copy_file(kPlugin, Library());
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path Extra() const { return root_ / "models/extra.xml"; }
  fs::path Campaign() const { return root_ / "campaign.json"; }
  fs::path Library() const { return root_ / "libmy_controller.so"; }
  fs::path Out() const { return root_ / "out"; }

  static std::string ExtraWith(int value) {
    return "<mujoco>\n  <custom>\n    <numeric name=\"provenance_test\" data=\"" +
           std::to_string(value) + "\"/>\n  </custom>\n</mujoco>\n";
  }
  static std::string CampaignWith(const std::string& description) {
    return nlohmann::json(
               {{"description", description},
                {"scenarios", {"scenarios/exp2.json"}},
                {"controllers", {"pid", "smc"}},
                {"samples", 2},
                {"seed", 3},
                {"set",
                 {{"/duration", 0.5}, {"/reference/table", {{{"t", 0}, {"q", {100, 130, 100}}}}}}}})
        .dump(2);
  }
  Outcome Sweep() const {
    return Eodbench("sweep --plugin " + Library().string() + " --campaign " + Campaign().string() +
                    " --out " + Out().string() + " --jobs 1");
  }

  // Changes one input with `edit`, expects the sweep to be refused naming `what`, with every
  // file of the folder as it was, then puts the input back and expects the sweep to pass.
  void RefusedUntilRestored(const fs::path& input, const std::string& changed,
                            const std::string& what) {
    SCOPED_TRACE(what);
    const std::map<std::string, std::string> before = Snapshot(Out());
    const std::string original = Read(input);
    Write(input, changed);
    const Outcome refused = Sweep();
    EXPECT_EQ(refused.code, 2) << refused.output;
    EXPECT_NE(refused.output.find(what + " changed"), std::string::npos) << refused.output;
    EXPECT_EQ(Snapshot(Out()), before);
    Write(input, original);
    const Outcome again = Sweep();
    EXPECT_EQ(again.code, 0) << again.output;
    EXPECT_EQ(Snapshot(Out()), before);
  }

  fs::path root_;
};

TEST_F(ProvenanceCli, ResultsNameTheBuildThePluginAndEveryFileTheModelReads) {
  const Outcome swept = Sweep();
  ASSERT_EQ(swept.code, 0) << swept.output;
  for (const char* file : {"campaign.json", "summary.json"}) {
    SCOPED_TRACE(file);
    const nlohmann::json j = nlohmann::json::parse(Read(Out() / file));
    const nlohmann::json& provenance = j["provenance"];
    EXPECT_FALSE(provenance["build"]["git"].get<std::string>().empty());
    ASSERT_EQ(provenance["plugins"].size(), 1u);
    EXPECT_EQ(provenance["plugins"][0]["library"], Library().string());
    EXPECT_EQ(provenance["plugins"][0]["sha256"], Sha256Sum(Library()));
    EXPECT_EQ(provenance["plugins"][0]["laws"][0]["name"], "smc");
    std::map<std::string, std::string> digests;  // path -> sha256
    for (const nlohmann::json& f : provenance["files"]) digests[f["path"]] = f["sha256"];
    for (const fs::path& input :
         {Campaign(), root_ / "scenarios/exp2.json", root_ / "models/eod3.xml", Extra()}) {
      EXPECT_EQ(digests[input.string()], Sha256Sum(input)) << input;
    }
  }
}

TEST_F(ProvenanceCli, AFolderIsRefusedWhenAnythingItsRunsReadHasChanged) {
  const Outcome swept = Sweep();
  ASSERT_EQ(swept.code, 0) << swept.output;

  RefusedUntilRestored(Library(), Read(Library()) + std::string("another build", 13),
                       "plugin " + Library().string() + " (law 'smc')");
  RefusedUntilRestored(Extra(), ExtraWith(2), "model file " + Extra().string());
  const fs::path model = root_ / "models/eod3.xml";
  std::string heavier = Read(model);
  heavier.insert(heavier.find("<include"), "<!-- another revision -->\n  ");
  RefusedUntilRestored(model, heavier, "model " + model.string());
  const fs::path scenario = root_ / "scenarios/exp2.json";
  nlohmann::json edited = nlohmann::json::parse(Read(scenario));
  edited["description"] = "edited";
  RefusedUntilRestored(scenario, edited.dump(2), "scenario " + scenario.string());
  RefusedUntilRestored(Campaign(), CampaignWith("edited"), "campaign file " + Campaign().string());
}

TEST_F(ProvenanceCli, ARunsJsonNamesTheScenarioTheModelItsIncludeAndTheParams) {
  const fs::path scenario = root_ / "scenarios/short.json";
  nlohmann::json short_run = nlohmann::json::parse(Read(root_ / "scenarios/exp2.json"));
  short_run["duration"] = 0.2;
  short_run["reference"]["table"] = {{{"t", 0}, {"q", {100, 130, 100}}}};
  Write(scenario, short_run.dump(2));
  const fs::path params = root_ / "pid.json";
  Write(params, R"({"kp": 300})");
  const Outcome ran =
      Eodbench("run --scenario " + scenario.string() + " --controller pid --params " +
               params.string() + " --out " + Out().string());
  ASSERT_EQ(ran.code, 0) << ran.output;
  const nlohmann::json report = nlohmann::json::parse(Read(Out() / "short-pid.json"));
  std::map<std::string, std::string> roles;  // path -> role
  for (const nlohmann::json& f : report["provenance"]["files"]) {
    EXPECT_EQ(f["sha256"], Sha256Sum(f["path"].get<std::string>())) << f["path"];
    roles[f["path"]] = f["role"];
  }
  EXPECT_EQ(roles,
            (std::map<std::string, std::string>{{scenario.string(), "scenario"},
                                                {(root_ / "models/eod3.xml").string(), "model"},
                                                {Extra().string(), "model file"},
                                                {params.string(), "params"}}));
  EXPECT_TRUE(report["provenance"]["plugins"].empty());  // none was loaded
}

// A reformatted file is not a changed one: scenario and campaign are compared as JSON.
TEST_F(ProvenanceCli, AReformattedScenarioIsTheSameScenario) {
  ASSERT_EQ(Sweep().code, 0);
  const fs::path scenario = root_ / "scenarios/exp2.json";
  Write(scenario, nlohmann::json::parse(Read(scenario)).dump());
  const Outcome again = Sweep();
  EXPECT_EQ(again.code, 0) << again.output;
}

TEST_F(ProvenanceCli, CompareRefusesToPairRunsOfDifferentScenariosUnderOneName) {
  ASSERT_EQ(Sweep().code, 0);
  const fs::path first = root_ / "first";
  fs::rename(Out(), first);
  Write(Extra(), ExtraWith(2));  // the same scenario name, another plant
  ASSERT_EQ(Sweep().code, 0);
  const Outcome refused = Eodbench("compare " + first.string() + " " + Out().string());
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("scenario_hashes.exp2"), std::string::npos) << refused.output;
  const Outcome same = Eodbench("compare " + first.string() + " " + first.string() + "/runs.csv");
  // The same folder twice is refused for its duplicate rows, not for its hashes.
  EXPECT_EQ(same.output.find("scenario_hashes"), std::string::npos) << same.output;
}

}  // namespace
}  // namespace eodbench
