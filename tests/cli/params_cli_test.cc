// --params NAME=FILE on every verb that runs several controllers (tables, sensitivity, identify,
// render): a file for a law the verb does not run, for a name that is no law, or with an unknown
// parameter is exit 2 with the same message on each, one line, before anything runs or is
// written; and "unknown controller" names the laws and how to load a plugin's.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::Outcome;

class ParamsCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("params_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Each verb with `pid` as its only controller (identify: its own three) and `params` given as
  // --params, writing into dir_/out.
  std::vector<std::string> Verbs(const std::string& params) const {
    const std::string out = " --out " + (dir_ / "out").string() + " --params " + params;
    const std::string scenario = testing::RepoScenario("exp2");
    return {
        "tables --controllers pid --scenarios " + scenario + out,
        "sensitivity --controllers pid --effects backlash_deg --paper-scenarios " + scenario + out,
        "identify" + out, "render --controller pid --scenario " + scenario + " --sequence 1" + out};
  }

  void ExpectRefused(const std::string& arguments, const std::string& expected) const {
    const Outcome r = Eodbench(arguments);
    EXPECT_EQ(r.code, 2) << arguments << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << arguments << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << arguments << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << arguments;
  }

  fs::path dir_;
};

TEST_F(ParamsCli, AFileForALawTheVerbDoesNotRunIsRefusedAlikeByEveryVerb) {
  const std::string file = testing::WriteText(dir_ / "ctpd.json", "{\"kp\": 500}\n").string();
  const std::vector<std::string> verbs = Verbs("ctpd=" + file);
  const std::string field = "command line: --params ctpd=" + file + ": 'ctpd' is not one of ";
  ExpectRefused(verbs[0], field + "the tables' controllers (pid); expected one of --controllers");
  ExpectRefused(verbs[1], field + "the study's controllers (pid); add it with --controllers");
  ExpectRefused(verbs[2], field +
                              "the controllers identify runs out of sample (pid, rcsmc, abftsmc); "
                              "add it with --controllers");
  const Outcome render = Eodbench(verbs[3]);
  if (render.output.find("built without off-screen rendering") != std::string::npos) return;
  ExpectRefused(verbs[3], field + "the --controller list (pid); add it there");
}

TEST_F(ParamsCli, AFileForANameThatIsNoLawSaysHowToLoadAPluginsLaw) {
  const std::string file = testing::WriteText(dir_ / "stsmc.json", "{\"k\": 1}\n").string();
  for (const std::string& verb : Verbs("stsmc=" + file)) {
    if (verb.rfind("render", 0) == 0 &&
        Eodbench(verb).output.find("built without off-screen") != std::string::npos) {
      continue;
    }
    ExpectRefused(verb, "command line: --params stsmc=" + file +
                            ": unknown controller 'stsmc'; expected one of pid, rcsmc, abftsmc, "
                            "ctpd, replay (built in; no plugin is loaded); a plugin's law is there "
                            "once its library is loaded: --plugin lib.so (repeatable) or "
                            "EODBENCH_PLUGIN_PATH=a.so:b.so");
  }
}

TEST_F(ParamsCli, AnUnknownParameterIsRefusedAlikeByEveryVerbBeforeAnythingRuns) {
  const std::string file = testing::WriteText(dir_ / "pid.json", "{\"kq\": 500}\n").string();
  for (const std::string& verb : Verbs("pid=" + file)) {
    if (verb.rfind("render", 0) == 0 &&
        Eodbench(verb).output.find("built without off-screen") != std::string::npos) {
      continue;
    }
    ExpectRefused(verb, file + ": kq: unknown parameter; known parameters are: kp, ki, kd");
  }
}

// identify's --params and --controllers are for the out-of-sample part: not with --fit-only,
// and not with --write-scenarios, which writes the common procedure's gains.
TEST_F(ParamsCli, IdentifyRefusesParamsWhereThereIsNoOutOfSamplePartToUseThem) {
  const std::string file = testing::WriteText(dir_ / "pid.json", "{\"kp\": 500}\n").string();
  const std::string identify =
      "identify --out " + (dir_ / "out").string() + " --params pid=" + file;
  ExpectRefused(identify + " --fit-only", "--params: applies to the out-of-sample part");
  ExpectRefused(identify + " --write-scenarios",
                "--write-scenarios: writes the common procedure's");
  ExpectRefused("identify --out " + (dir_ / "out").string() + " --controllers rcsmc",
                "'rcsmc' is one of the paper's controllers, which run out of sample anyway");
}

// Where a verb takes one controller, an unknown name gets the same message.
TEST_F(ParamsCli, AnUnknownControllerIsNamedWithTheBuiltInsAndHowToLoadAPlugin) {
  for (const std::string& arguments :
       {"run --controller stsmc --scenario " + testing::RepoScenario("exp2"),
        std::string("tune --controller stsmc --budget 2"),
        "tables --controllers stsmc --scenarios " + testing::RepoScenario("exp2") + " --out " +
            (dir_ / "out").string()}) {
    ExpectRefused(arguments,
                  "unknown controller 'stsmc'; expected one of pid, rcsmc, abftsmc, ctpd");
    const Outcome r = Eodbench(arguments);
    EXPECT_NE(r.output.find("no plugin is loaded); a plugin's law is there once its library is "
                            "loaded: --plugin lib.so (repeatable) or EODBENCH_PLUGIN_PATH="),
              std::string::npos)
        << arguments << ": " << r.output;
  }
}

}  // namespace
}  // namespace eodbench
