// The regression gate with a controller it has no thresholds for (a plugin's, a new law's):
// `check` lists it, `--require-all` fails on it, `thresholds --merge` adds its bounds and leaves
// the others alone. And `tables --params`, `tune --bound/--start`, refused when malformed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class GateCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("gate_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  // tables for `controllers` on exp1 into dir_/name; returns its tables.json.
  fs::path Tables(const std::string& name, const std::string& controllers) {
    const testing::Outcome r =
        Eodbench("tables --controllers " + controllers + " --scenarios " +
                 testing::RepoScenario("exp1") + " --out " + (dir_ / name).string());
    EXPECT_EQ(r.code, 0) << r.output;
    return dir_ / name / "tables.json";
  }
  fs::path dir_;
};

TEST_F(GateCli, CheckListsAControllerWithoutThresholdsAndRequireAllFailsOnIt) {
  const fs::path tables = Tables("both", "pid ctpd");
  const fs::path thresholds = dir_ / "thresholds.json";
  testing::Outcome r = Eodbench("thresholds --controllers pid --results " + tables.string() +
                                " --out " + thresholds.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(ReadJson(thresholds)["thresholds"]["exp1"].contains("ctpd"));

  const std::string check =
      "check --thresholds " + thresholds.string() + " --results " + tables.string();
  r = Eodbench(check);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 run(s) without thresholds, not checked:\n  exp1 ctpd\n"),
            std::string::npos)
      << r.output;
  r = Eodbench(check + " --require-all");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("exp1 ctpd"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--require-all: a failure"), std::string::npos) << r.output;

  // --merge adds ctpd's bounds; pid's stay exactly as they were.
  const nlohmann::json before = ReadJson(thresholds);
  r = Eodbench("thresholds --controllers ctpd --merge --results " + tables.string() + " --out " +
               thresholds.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json after = ReadJson(thresholds);
  EXPECT_EQ(after["thresholds"]["exp1"]["pid"], before["thresholds"]["exp1"]["pid"]);
  EXPECT_TRUE(after["thresholds"]["exp1"].contains("ctpd"));
  EXPECT_EQ(after["rule"], before["rule"]);
  r = Eodbench(check + " --require-all");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("check: every metric within its threshold"), std::string::npos)
      << r.output;
}

TEST_F(GateCli, AThresholdWithoutAResultSaysNoResult) {
  const fs::path both = Tables("both", "pid ctpd");
  const fs::path pid_only = Tables("pid", "pid");
  const fs::path thresholds = dir_ / "thresholds.json";
  ASSERT_EQ(
      Eodbench("thresholds --results " + both.string() + " --out " + thresholds.string()).code, 0);
  const testing::Outcome r =
      Eodbench("check --thresholds " + thresholds.string() + " --results " + pid_only.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("exp1 ctpd: no result"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("over threshold"), std::string::npos) << r.output;
}

TEST_F(GateCli, BadMergesExitTwoAndLeaveTheFileAsItWas) {
  const fs::path tables = Tables("both", "pid ctpd");
  const fs::path thresholds = dir_ / "thresholds.json";
  ASSERT_EQ(Eodbench("thresholds --controllers pid --results " + tables.string() + " --out " +
                     thresholds.string())
                .code,
            0);
  const std::string before = ReadText(thresholds);
  const std::string base =
      "thresholds --results " + tables.string() + " --out " + thresholds.string();
  struct Case {
    std::string arguments;
    std::string expected;
  };
  for (const Case& c : {
           Case{" --merge", "--merge: expected --controllers too"},
           Case{" --merge --controllers ctpd --relative 0.2",
                "rule: expected the rule of these bounds"},
           Case{" --merge --controllers abftsmc", "'abftsmc' has no bound to derive"},
           Case{" --merge --controllers ctpd ctpd", "'ctpd' is given twice"},
       }) {
    const testing::Outcome r = Eodbench(base + c.arguments);
    EXPECT_EQ(r.code, 2) << c.arguments << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.arguments << ": " << r.output;
    EXPECT_EQ(ReadText(thresholds), before) << c.arguments;
  }
  const testing::Outcome r =
      Eodbench("thresholds --controllers ctpd --merge --results " + tables.string() + " --out " +
               (dir_ / "missing.json").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.json"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "missing.json"));
}

TEST_F(GateCli, TablesParamsAppliesAFileToItsControllerOnly) {
  const fs::path params = testing::WriteText(dir_ / "pid.json", "{\"kp\": 500}\n");
  const testing::Outcome r =
      Eodbench("tables --controllers pid ctpd --params pid=" + params.string() + " --scenarios " +
               testing::RepoScenario("exp1") + " " + testing::RepoScenario("exp2") + " --out " +
               (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json tables = ReadJson(dir_ / "out" / "tables.json");
  for (const char* experiment : {"exp1", "exp2"}) {
    EXPECT_EQ(tables["experiments"][experiment]["pid"]["parameters"]["kp"], 500.0) << experiment;
    EXPECT_EQ(tables["experiments"][experiment]["ctpd"]["parameters"]["kp"], 2573.0) << experiment;
  }
}

TEST_F(GateCli, BadParamsAndBoxesExitTwoWritingNothing) {
  const fs::path params = testing::WriteText(dir_ / "pid.json", "{\"kp\": 500}\n");
  const fs::path unknown = testing::WriteText(dir_ / "unknown.json", "{\"kq\": 500}\n");
  const fs::path out = dir_ / "out";
  const std::string tables = "tables --controllers pid --scenarios " +
                             testing::RepoScenario("exp1") + " --out " + out.string() +
                             " --params ";
  const std::string tune =
      "tune --controller pid --budget 2 --out " + (out / "t.json").string() + " ";
  struct Case {
    std::string arguments;
    std::string expected;
  };
  for (const Case& c : {
           Case{tables + "pid", "--params: expected NAME=FILE"},
           Case{tables + "=" + params.string(), "--params: expected NAME=FILE"},
           Case{tables + "ctpd=" + params.string(), "'ctpd' is not one of the tables' controllers"},
           Case{tables + "pid=" + params.string() + " --params pid=" + params.string(),
                "'pid' is given twice"},
           Case{tables + "pid=" + unknown.string(), "kq"},
           Case{tables + "pid=" + (dir_ / "nothing.json").string(), "nothing.json"},
           Case{tune + "--bound kp=5", "--bound: expected NAME=LOWER:UPPER"},
           Case{tune + "--bound kp=a:5", "got 'a' in 'kp=a:5'"},
           Case{tune + "--bound kp=50:20", "'kp': expected finite lower < upper, got [50, 20]"},
           Case{tune + "--start kp=5", "'kp': expected a start in [10, 3000], got 5"},
           Case{tune + "--start kq=5", "expected one of the law's parameters"},
           Case{tune + "--start derivative_time=0.1", "derivative_time.lower: is missing"},
       }) {
    const testing::Outcome r = Eodbench(c.arguments);
    EXPECT_EQ(r.code, 2) << c.arguments << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.arguments << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
}

TEST_F(GateCli, TuneBoxFileAddsAParameterAndWarnsWhenWorseThanTheDefaults) {
  // A box that only allows a far too small kp: the result is on its bound and worse than
  // the defaults (kp 400), and tune says both.
  const fs::path box = testing::WriteText(
      dir_ / "box.json",
      "{\"kp\": {\"lower\": 10, \"upper\": 20, \"start\": 20}, "
      "\"derivative_time\": {\"lower\": 0.005, \"upper\": 0.02, \"start\": 0.01}}\n");
  const testing::Outcome r = Eodbench("tune --controller pid --budget 3 --box " + box.string() +
                                      " --scenario " + testing::RepoScenario("exp1"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"derivative_time\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tune: warning: kp = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bound of its box [10, 20]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is worse than the defaults' J"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace eodbench
