// Names that reach file names are refused at the door (bench/io/names.h): a campaign label, a
// campaign's scenario stem and a scenario named by its file's stem, each with exit 2, one line
// naming the file, the field and the rule, and nothing written anywhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

const std::string kRule = "expected 1 to 64 letters, digits, '_', '.' or '-' (not first)";

std::string Scenarios() { return std::string(build_paths::SourceDir()) + "/scenarios"; }

// Every path under `dir`, to see that nothing was written.
size_t Entries(const fs::path& dir) {
  return static_cast<size_t>(
      std::distance(fs::recursive_directory_iterator(dir), fs::recursive_directory_iterator()));
}

struct Case {
  const char* name;
  const char* label;  // a campaign controller label, as JSON text
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class CampaignLabelTest : public ::testing::TestWithParam<Case> {};

// What an attack did: a label that walks out of --out once it is part of a trace file's name
// (sweep --traces), and one that breaks the CSV's rows.
TEST_P(CampaignLabelTest, IsExit2BeforeAnythingRuns) {
  const fs::path dir = testing::ScratchFolder(std::string("names_label_") + GetParam().name);
  fs::create_directories(dir / "deep" / "er");
  const fs::path campaign = testing::WriteText(
      dir / "deep" / "er" / "c.json",
      std::string(R"({"scenarios": [")") + Scenarios() +
          R"(/exp2.json"], "controllers": [{"name": "pid", "label": )" + GetParam().label +
          R"(}], "samples": 1, "seed": 1, "set": {"/duration": 1}})");
  const size_t before = Entries(dir);
  const testing::Outcome r = Eodbench("sweep --campaign " + campaign.string() + " --out " +
                                      (dir / "deep" / "er" / "out").string() + " --traces");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(campaign.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("controllers[0]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(kRule), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(Entries(dir), before) << "something was written";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Labels, CampaignLabelTest,
                         ::testing::Values(Case{"Traversal", R"("a/../../../../x")"},
                                           Case{"LineBreak", R"("pid\ncopy")"},
                                           Case{"Comma", R"("pid,soft")"},
                                           Case{"Dotdot", R"("..")"}, Case{"Empty", R"("")"}),
                         [](const auto& info) { return std::string(info.param.name); });

// A scenario without a "name" is named by its file's stem, which then names its results.
TEST(ScenarioName, AStemThatBreaksTheRuleNeedsAName) {
  const fs::path dir = testing::ScratchFolder("names_stem");
  std::ifstream in(Scenarios() + "/exp2.json");
  std::string moved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string model = "\"model\": \"../models/eod3.xml\"";
  const size_t at = moved.find(model);
  ASSERT_NE(at, std::string::npos);
  moved.replace(at, model.size(),
                "\"model\": \"" + std::string(build_paths::SourceDir()) + "/models/eod3.xml\"");
  ASSERT_EQ(moved.find("\"name\""), std::string::npos) << "exp2.json is named by its stem";
  const fs::path file = testing::WriteText(dir / "my exp2.json", moved);
  const testing::Outcome r = Eodbench("run --scenario \"" + file.string() +
                                      "\" --controller pid --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'my exp2'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(kRule), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // The same file with a "name" runs.
  moved.insert(moved.find('{') + 1, "\"name\": \"my-exp2\",");
  testing::WriteText(file, moved);
  const testing::Outcome ok = Eodbench("run --scenario \"" + file.string() +
                                       "\" --controller pid --out " + (dir / "out").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  fs::remove_all(dir);
}

// A campaign's scenarios are keyed by their stems.
TEST(CampaignScenario, AStemThatBreaksTheRuleIsExit2) {
  const fs::path dir = testing::ScratchFolder("names_campaign_stem");
  fs::copy_file(Scenarios() + "/exp2.json", dir / "exp 2.json");
  const fs::path campaign = testing::WriteText(
      dir / "c.json", std::string(R"({"scenarios": [")") + (dir / "exp 2.json").string() +
                          R"("], "controllers": ["pid"], "samples": 1, "seed": 1})");
  const testing::Outcome r =
      Eodbench("sweep --campaign " + campaign.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'exp 2'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(kRule), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eodbench
