// A plugin's parameters reach every verb that runs several controllers: sensitivity and identify
// run the example plugin's law with its --params file and record the file in their reports, and
// render draws each law with its own file; in each the numbers differ from the defaults'.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"
#include "tests/identify/short_real_arm.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Eodbench;
using testing::Outcome;

const std::string kPlugin = EODBENCH_EXAMPLE_PLUGIN;

std::string WithPlugin(const std::string& arguments) {
  return "--plugin " + kPlugin + " " + arguments;
}

json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return json::parse(in);
}

class PluginParams : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchFolder(std::string("plugin_params_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    // The plugin's law with a sliding surface ten times slower than its default (lambda 20 1/s).
    slow_ = testing::WriteText(dir_ / "smc-slow.json", "{\"lambda\": 2}\n");
    // One step, 1.5 s: enough for the slow surface to lag visibly.
    scenario_ = testing::WriteText(dir_ / "short.json",
                                   testing::ScenarioWith("\"name\": \"short\", \"duration\": 1.5"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  fs::path slow_;
  fs::path scenario_;
};

TEST_F(PluginParams, SensitivityRunsThePluginWithItsFileAndRecordsIt) {
  const std::string study =
      "sensitivity --controllers pid,smc --effects backlash_deg "
      "--paper-scenarios " +
      scenario_.string() + " --out ";
  Outcome r = Eodbench(WithPlugin(study + (dir_ / "defaults").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  r = Eodbench(WithPlugin(study + (dir_ / "slow").string() + " --params smc=" + slow_.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  const json defaults = ReadJson(dir_ / "defaults" / "sensitivity.json");
  const json slow = ReadJson(dir_ / "slow" / "sensitivity.json");
  EXPECT_EQ(defaults["params"], json::parse(R"({"pid": {"set": "scenario"},
                                                "smc": {"set": "scenario"}})"));
  EXPECT_EQ(slow["params"],
            json({{"pid", {{"set", "scenario"}}},
                  {"smc", {{"set", "--params"}, {"file", slow_.generic_string()}}}}));
  const std::string md = testing::Read(dir_ / "slow" / "sensitivity.md");
  EXPECT_NE(md.find("Parameters: PID the scenario's own; smc `--params` (`" +
                    slow_.generic_string() + "`)."),
            std::string::npos)
      << md;
  // On every plant, smc's numbers moved and PID's did not.
  ASSERT_EQ(slow["results"].size(), 3u);  // the baseline, backlash low and high
  for (size_t p = 0; p < slow["results"].size(); ++p) {
    const json& before = defaults["results"][p]["scenarios"]["short"]["controllers"];
    const json& after = slow["results"][p]["scenarios"]["short"]["controllers"];
    EXPECT_EQ(before["pid"], after["pid"]) << p;
    EXPECT_NE(before["smc"]["headline"]["rmse_10s"], after["smc"]["headline"]["rmse_10s"]) << p;
  }
}

// identify --controllers smc --params smc=FILE: the plugin's law runs the fitted exp1-exp3 with
// its file; identification.json records the file, and its cells differ from those of the law
// re-tuned there (its box's start: the defaults).
TEST_F(PluginParams, IdentifyRunsThePluginOutOfSampleWithItsFileAndRecordsIt) {
  const fs::path scenarios = testing::CopyScenarios(dir_ / "copy");
  // The arm held fixed and every budget at its least: the out-of-sample part is what is tested.
  testing::WriteText(dir_ / "bounds.json",
                     R"({"worm_efficiency": [0.4, 0.4], "drag_nm": [10, 10],
                         "backlash_deg": [0.5, 0.5], "deadband_v": [0.5, 0.5],
                         "resistance_scale": [1.1, 1.1], "latency_samples": [1, 1]})");
  const std::string identify =
      "identify --scenarios " + scenarios.string() + " --paper " +
      std::string(build_paths::SourceDir()) + "/reports/paper.json --bounds " +
      (dir_ / "bounds.json").string() +
      " --starts 1 --budget 0 --finalists 0 --profile-points 2 --profile-budget 0 --refine 0 "
      "--tune-budget 1 --baseline-starts 1 --baseline-searches 0 --baseline-budget 1 "
      "--controllers smc --out ";
  Outcome r = Eodbench(WithPlugin(identify + (dir_ / "retuned").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  r = Eodbench(WithPlugin(identify + (dir_ / "slow").string() + " --params smc=" + slow_.string() +
                          " --params pid=" + slow_.string()));
  EXPECT_EQ(r.code, 2) << r.output;  // lambda is no parameter of PID
  EXPECT_NE(r.output.find("smc-slow.json: lambda: unknown parameter"), std::string::npos)
      << r.output;
  r = Eodbench(WithPlugin(identify + (dir_ / "slow").string() + " --params smc=" + slow_.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  const json retuned = ReadJson(dir_ / "retuned" / "identification.json")["out_of_sample"];
  const json slow = ReadJson(dir_ / "slow" / "identification.json")["out_of_sample"];
  EXPECT_EQ(retuned["params"]["smc"], json({{"set", "retuned"}}));
  EXPECT_EQ(slow["params"]["smc"], json({{"set", "--params"}, {"file", slow_.generic_string()}}));
  for (const char* law : {"pid", "rcsmc"}) EXPECT_EQ(slow["params"][law]["set"], "retuned");
  EXPECT_EQ(slow["params"]["abftsmc"], json({{"set", "defaults"}}));
  // 3 experiments x 3 metrics x 3 joints of smc, with no paper value; the paper's three as before.
  ASSERT_EQ(slow["others"].size(), 27u);
  EXPECT_EQ(slow["cells"], retuned["cells"]);
  int differ = 0;
  for (size_t k = 0; k < slow["others"].size(); ++k) {
    EXPECT_EQ(slow["others"][k]["controller"], "smc");
    EXPECT_TRUE(slow["others"][k]["paper"].is_null());
    differ += slow["others"][k]["ours"] != retuned["others"][k]["ours"];
  }
  EXPECT_GT(differ, 0);
  const std::string md = testing::Read(dir_ / "slow" / "real-arm.md");
  EXPECT_NE(md.find("smc `" + slow_.generic_string() +
                    "` runs with a parameter file instead (`--params`)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### Beside the paper's controllers"), std::string::npos) << md;
}

// render --controller pid,smc --params smc=FILE: smc's picture changes, PID's does not; and
// the one-controller form --params FILE is the same as --params smc=FILE.
TEST_F(PluginParams, RenderDrawsEachLawWithItsOwnFile) {
  const std::string render = "render --scenario " + scenario_.string() +
                             " --sequence 0.3,0.6 --width 160 --height 120 --out ";
  Outcome r = Eodbench(WithPlugin(render + (dir_ / "defaults").string() + " --controller pid,smc"));
  if (r.output.find("built without off-screen rendering") != std::string::npos) {
    GTEST_SKIP() << r.output;
  }
  ASSERT_EQ(r.code, 0) << r.output;
  r = Eodbench(WithPlugin(render + (dir_ / "slow").string() +
                          " --controller pid,smc --params smc=" + slow_.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(testing::Read(dir_ / "defaults" / "short-pid-sequence.png"),
            testing::Read(dir_ / "slow" / "short-pid-sequence.png"));
  EXPECT_NE(testing::Read(dir_ / "defaults" / "short-smc-sequence.png"),
            testing::Read(dir_ / "slow" / "short-smc-sequence.png"));
  r = Eodbench(WithPlugin(render + (dir_ / "one").string() + " --controller smc --params " +
                          slow_.string() + " --trace " + (dir_ / "one.csv").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  r = Eodbench(WithPlugin(render + (dir_ / "named").string() + " --controller smc --params smc=" +
                          slow_.string() + " --trace " + (dir_ / "named.csv").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(testing::Read(dir_ / "one.csv"), testing::Read(dir_ / "named.csv"));
  EXPECT_EQ(testing::Read(dir_ / "one" / "short-smc-sequence.png"),
            testing::Read(dir_ / "slow" / "short-smc-sequence.png"));
}

// "unknown controller" names the loaded plugin's laws beside the built-ins.
TEST_F(PluginParams, AnUnknownControllerNamesTheLoadedPluginsLaws) {
  const Outcome r = Eodbench(WithPlugin("run --controller stsmc --scenario " + scenario_.string()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown controller 'stsmc'; expected one of pid, rcsmc, abftsmc, ctpd, "
                          "replay (built in) or smc (plugin "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(fs::path(kPlugin).filename().string() +
                          "); a plugin's law is there once its library is loaded: --plugin lib.so"),
            std::string::npos)
      << r.output;
}

// tune's progress goes to stderr, one line per search step at most once a second and for the
// last; stdout holds the JSON report alone, the same with --quiet, which silences the progress.
TEST_F(PluginParams, TuneAndProtocolPrintProgressOnStderrOnly) {
  const std::string tune =
      WithPlugin("tune --controller smc --budget 3 --scenario " + scenario_.string());
  Outcome r = Eodbench(tune + " 2>" + (dir_ / "err.txt").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const json report = json::parse(r.output);  // stdout: the JSON alone
  EXPECT_EQ(report["evaluations"], 3);
  const std::string err = testing::Read(dir_ / "err.txt");
  EXPECT_NE(err.find("tune: smc on short: evaluation 1 of 3, best J "), std::string::npos) << err;
  EXPECT_NE(err.find("tune: smc on short: evaluation 3 of 3, best J "), std::string::npos) << err;
  r = Eodbench(tune + " --quiet 2>" + (dir_ / "quiet.txt").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(json::parse(r.output), report);
  EXPECT_EQ(testing::Read(dir_ / "quiet.txt").find("evaluation"), std::string::npos);

  // protocol: a line per (profile, controller), its summary on stdout as before.
  r = Eodbench(WithPlugin("protocol --controllers pid,smc --profile short=" + scenario_.string() +
                          " --profiles short --budget 2 --out " + (dir_ / "protocol").string() +
                          " 2>" + (dir_ / "protocol.txt").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("wrote ", 0), 0u) << r.output;
  EXPECT_EQ(r.output.find("evaluation 1 of"), std::string::npos) << r.output;
  const std::string progress = testing::Read(dir_ / "protocol.txt");
  for (const char* law : {"pid", "smc"}) {
    EXPECT_NE(progress.find(std::string("protocol: short ") + law + ": evaluation 2 of 2"),
              std::string::npos)
        << progress;
  }
}

}  // namespace
}  // namespace eodbench
