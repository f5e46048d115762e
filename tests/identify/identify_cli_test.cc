// eodbench identify end to end: repeatable for any thread count, and bad input refused with
// nothing written. Small budgets and short copies of the scenarios keep it cheap; the procedure
// is the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"
#include "tests/identify/short_real_arm.h"

namespace eodbench::testing {
namespace {

namespace fs = std::filesystem;

// The --write-scenarios targets of a copy made by CopyScenarios: never the source tree's.
std::string Targets(const fs::path& root) {
  return " --precision " + (root / "scenarios" / "precision" / "knocks.json").string() +
         " --campaign " + (root / "campaigns" / "real-arm.json").string() + " ";
}

// The smallest budgets that still search: two Latin-hypercube starts per latency, Nelder-Mead
// and the re-tuning each one step beyond their start, the two ends of every profile.
const std::string kSmall =
    " --starts 2 --budget 2 --profile-points 2 --profile-budget 2 --refine 1 --tune-budget 2 "
    "--finalists 1 --final-budget 2 --baseline-starts 2 --baseline-searches 1 --baseline-budget "
    "2 ";

TEST(IdentifyCli, SameSeedSameReportsAndScenariosForOneOrTwoJobs) {
  const fs::path dir = ScratchFolder("identify_det");
  std::ofstream(dir / "bounds.json") << R"({"latency_samples": [1, 2]})";
  std::string outputs[2];
  nlohmann::json report;
  nlohmann::json scenario;
  nlohmann::json precision;
  // Both runs in the same folder (the reports echo the scenario's path), each from a fresh copy.
  const fs::path root = dir / "run";
  for (int jobs = 1; jobs <= 2; ++jobs) {
    fs::remove_all(root);
    const fs::path scenarios = CopyScenarios(root);
    const Outcome o =
        Eodbench("identify --scenarios " + scenarios.string() + " --paper " +
                 std::string(build_paths::SourceDir()) + "/reports/paper.json --out " +
                 (root / "out").string() + " --bounds " + (dir / "bounds.json").string() + kSmall +
                 Targets(root) + "--write-scenarios --jobs " + std::to_string(jobs));
    ASSERT_EQ(o.code, 0) << o.output;
    outputs[jobs - 1] =
        Read(root / "out" / "identification.json") + Read(root / "out" / "real-arm.md");
    for (const char* e : {"exp1.json", "exp2.json", "exp3.json"})
      outputs[jobs - 1] += Read(scenarios / e);
    for (const fs::path& f :
         {root / "scenarios" / "precision" / "knocks.json", root / "campaigns" / "real-arm.json",
          root / "scenarios" / "params" / "pid-paper.json",
          root / "scenarios" / "params" / "rcsmc-paper.json"}) {
      ASSERT_TRUE(fs::is_regular_file(f)) << f;
      outputs[jobs - 1] += Read(f);
    }
    precision = nlohmann::json::parse(Read(root / "scenarios" / "precision" / "knocks.json"));
    report = nlohmann::json::parse(Read(root / "out" / "identification.json"));
    scenario = nlohmann::json::parse(Read(scenarios / "exp2.json"));
  }
  EXPECT_EQ(outputs[0], outputs[1]);
  const nlohmann::json& j = report;
  EXPECT_EQ(j["procedure"]["seed"], 1);
  EXPECT_EQ(j["procedure"]["budget"], 2);
  EXPECT_EQ(j["fit"]["values"].size(), 6u);
  EXPECT_EQ(j["out_of_sample"]["cells"].size(),
            81u);  // 3 experiments x 3 controllers x 3 metrics x 3 joints
  // The written scenarios carry the fit and the re-tuned gains.
  const nlohmann::json& s = scenario;
  EXPECT_EQ(s["plant"]["worm_efficiency"], j["fit"]["values"]["worm_efficiency"]);
  EXPECT_EQ(s["sensors"]["latency_samples"], j["fit"]["values"]["latency_samples"]);
  EXPECT_EQ(s["controllers"]["pid"], j["retuned"]["gains"]["pid"]);
  EXPECT_FALSE(s["controllers"].contains("abftsmc"));
  // The precision suite got the same arm and gains.
  EXPECT_EQ(precision["plant"], s["plant"]);
  EXPECT_EQ(precision["controllers"], s["controllers"]);
  fs::remove_all(dir);
}

TEST(IdentifyCli, OutOfRangeBoundIsExit2NamingFileKeyAndRangeWritingNothing) {
  const fs::path dir = ScratchFolder("identify_bad_bound");
  std::ofstream(dir / "bounds.json") << R"({"backlash_deg": [0.5, 12]})";
  const Outcome o = Eodbench("identify --out " + (dir / "out").string() + " --bounds " +
                             (dir / "bounds.json").string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("bounds.json: backlash_deg: expected lower <= upper within [0, 10] deg"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(IdentifyCli, MissingPaperFileIsExit2NamingItWritingNothing) {
  const fs::path dir = ScratchFolder("identify_no_paper");
  const Outcome o = Eodbench("identify --out " + (dir / "out").string() + " --paper " +
                             (dir / "nope.json").string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find((dir / "nope.json").string()), std::string::npos) << o.output;
  EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << o.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(IdentifyCli, PaperWithoutAPositiveTargetIsExit2) {
  const fs::path dir = ScratchFolder("identify_bad_paper");
  nlohmann::json paper =
      nlohmann::json::parse(Read(fs::path(build_paths::SourceDir()) / "reports" / "paper.json"));
  paper["experiments"]["exp1"]["settling_time"]["abftsmc"][1] = nullptr;
  std::ofstream(dir / "paper.json") << paper.dump();
  const Outcome o = Eodbench("identify --out " + (dir / "out").string() + " --paper " +
                             (dir / "paper.json").string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("abftsmc[1]: expected a positive settling time"), std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eodbench::testing
