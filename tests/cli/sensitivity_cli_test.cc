// eodbench sensitivity on the command line: a tiny study writes both files, the same bytes on
// one and on two threads; bad input is exit 2, one line naming the file or flag, the field and
// what was expected, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::ScenarioWith;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class SensitivityCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchFolder("sensitivity");
    std::ofstream(dir_ / "step.json") << ScenarioWith("\"name\": \"step\"");
    std::ofstream(dir_ / "hold.json") << ScenarioWith(
        "\"name\": \"hold\", \"initial_pose\": [100, 130, 100], \"payload_mass\": 10");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Tiny(const std::string& out, const std::string& extra = "") const {
    return "sensitivity --controllers pid,rcsmc --effects deadband_v,latency_samples "
           "--paper-scenarios " +
           (dir_ / "step.json").string() + " --precision-scenarios " +
           (dir_ / "hold.json").string() + " --out " + (dir_ / out).string() + " " + extra;
  }
  void ExpectRefused(const std::string& arguments, const std::vector<std::string>& expected) const {
    const testing::Outcome o = Eodbench(arguments);
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << o.output;
    for (const std::string& e : expected)
      EXPECT_NE(o.output.find(e), std::string::npos) << e << " in " << o.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "something was written";
  }

  fs::path dir_;
};

TEST_F(SensitivityCli, TinyStudyIsTheSameOnOneAndTwoThreads) {
  const testing::Outcome one = Eodbench(Tiny("one", "--jobs 1"));
  ASSERT_EQ(one.code, 0) << one.output;
  const testing::Outcome two = Eodbench(Tiny("two", "--jobs 2"));
  ASSERT_EQ(two.code, 0) << two.output;
  EXPECT_NE(one.output.find("20 runs"), std::string::npos) << one.output;  // (1 + 2 x 2) x 2 x 2
  for (const char* file : {"sensitivity.json", "sensitivity.md"}) {
    const std::string a = Slurp(dir_ / "one" / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, Slurp(dir_ / "two" / file)) << file;
  }
  const nlohmann::json j = nlohmann::json::parse(Slurp(dir_ / "one" / "sensitivity.json"));
  EXPECT_EQ(j["plants"].size(), 5u);
  EXPECT_EQ(j["effects"][1]["key"], "latency_samples");
  EXPECT_EQ(j["effects"][1]["high"], 3);
  EXPECT_TRUE(j["results"][0]["scenarios"]["hold"]["rankings"].contains("limit_cycle"));
  EXPECT_TRUE(j["results"][0]["scenarios"]["step"]["rankings"].contains("rmse_10s"));
}

TEST_F(SensitivityCli, UnknownEffectIsRefused) {
  ExpectRefused(
      Tiny("out", "--effects backlash"),
      {"command line: --effects: unknown effect 'backlash'", "backlash_deg", "latency_samples"});
}

TEST_F(SensitivityCli, LevelOutsideTheLegalRangeIsRefused) {
  ExpectRefused(Tiny("out", "--level deadband_v=0.5:7"),
                {"command line: --level deadband_v (high): expected a number in [0, 6] V, got 7"});
  ExpectRefused(
      Tiny("out", "--level latency_samples=1.5:2"),
      {"--level latency_samples (low): expected a whole number in [0, 20] samples, got 1.5"});
  ExpectRefused(Tiny("out", "--level deadband_v=1"), {"--level: expected KEY=LOW:HIGH"});
  ExpectRefused(Tiny("out", "--level backlash_deg=1:2"), {"--level", "not among --effects"});
}

TEST_F(SensitivityCli, LevelWithLowAboveHighOrGivenTwiceIsRefused) {
  ExpectRefused(Tiny("out", "--level deadband_v=5:1"),
                {"command line: --level: got 'deadband_v=5:1'", "LOW < HIGH"});
  ExpectRefused(Tiny("out", "--level deadband_v=1:2 --level deadband_v=0.5:3"),
                {"command line: --level: 'deadband_v' is given twice", "one --level per effect"});
}

TEST_F(SensitivityCli, BadScenarioIsRefusedEvenWhereTheStudyWouldStripIt) {
  std::ofstream(dir_ / "step.json")
      << ScenarioWith("\"name\": \"step\", \"plant\": {\"backlash_deg\": 20}");
  ExpectRefused(Tiny("out"), {(dir_ / "step.json").string() + ": plant.backlash_deg", "[0, 10]"});
}

TEST_F(SensitivityCli, UnknownControllerIsRefused) {
  ExpectRefused(Tiny("out", "--controllers nope"), {"--controllers", "nope"});
}

}  // namespace
}  // namespace eodbench
