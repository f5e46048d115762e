// eodbench compare from the outside: rows of one or several runs.csv paired by (scenario,
// sample), and each kind of bad input refused with exit 2, a line naming the file and the
// field, and no --json written. tests/bench/campaign/paired_scipy_test.py checks the numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

constexpr const char* kHeader =
    "run,sample,scenario,controller,/payload_mass,status,failed,iae_q1,iae_q2,iae_q3,rmse_q1,"
    "rmse_q2,rmse_q3,steady_rmse_q1,steady_rmse_q2,steady_rmse_q3,limit_cycle_q1,limit_cycle_q2,"
    "limit_cycle_q3,reason";

// One row: the four metrics of each joint are `value`, `value` + 1, `value` + 2.
std::string Row(long long sample, const std::string& controller, double mass, double value) {
  std::string line = "0," + std::to_string(sample) + ",exp2," + controller + "," +
                     nlohmann::json(mass).dump() + ",ok,0";
  for (int m = 0; m < 4; ++m) {
    for (int j = 0; j < 3; ++j) line += "," + nlohmann::json(value + j + 0.1 * m).dump();
  }
  return line + ",";
}

// Eight samples of pid (lower) and abftsmc; each controller's rows on their own when asked.
std::string Runs(bool pid = true, bool abftsmc = true, double mass_shift = 0.0) {
  std::string text = std::string(kHeader) + "\n";
  for (int i = 0; i < 8; ++i) {
    const double mass = 0.5 * i + mass_shift;
    if (pid) text += Row(i, "pid", mass, 1.0 + 0.011 * i * i) + "\n";
    if (abftsmc) text += Row(i, "abftsmc", mass, 1.5 + 0.03 * i) + "\n";
  }
  return text;
}

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("compare"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) const {
    return testing::WriteText(dir_ / name, text);
  }
  // Runs compare with --json into the scratch folder; expects exit 2, no JSON, and returns
  // what it said.
  std::string Refused(const std::string& arguments) const {
    const testing::Outcome r = Eodbench("compare " + arguments + " --json " + Json().string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_FALSE(fs::exists(Json()));
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output;
    return r.output;
  }
  fs::path Json() const { return dir_ / "out.json"; }
  fs::path dir_;
};

TEST_F(CompareCli, PairsAFolderAndSplitFilesAlike) {
  fs::create_directory(dir_ / "campaign");
  Write("campaign/runs.csv", Runs());
  const testing::Outcome whole =
      Eodbench("compare " + (dir_ / "campaign").string() + " --json " + Json().string());
  ASSERT_EQ(whole.code, 0) << whole.output;
  EXPECT_NE(whole.output.find("pid's IAE is lower than abftsmc's"), std::string::npos)
      << whole.output;
  nlohmann::json a = nlohmann::json::parse(ReadText(Json()));
  ASSERT_EQ(a["scenarios"].size(), 1u);
  const nlohmann::json& block = a["scenarios"][0]["pairs"][0]["paired"][0];
  EXPECT_EQ(block["metric"], "iae");
  EXPECT_EQ(block["n"], 8);
  EXPECT_EQ(block["sign"]["negative"], 8);
  EXPECT_EQ(block["wilcoxon"]["method"], "exact");
  // The same rows in two files, one per controller: the same comparison.
  const fs::path pid = Write("pid.csv", Runs(true, false));
  const fs::path abftsmc = Write("abftsmc.csv", Runs(false, true));
  const testing::Outcome split =
      Eodbench("compare " + pid.string() + " " + abftsmc.string() + " --json " + Json().string());
  ASSERT_EQ(split.code, 0) << split.output;
  nlohmann::json b = nlohmann::json::parse(ReadText(Json()));
  a.erase("inputs");
  b.erase("inputs");
  EXPECT_EQ(a, b);
  // --metric chooses, in its order.
  const testing::Outcome chosen = Eodbench("compare " + (dir_ / "campaign").string() +
                                           " --metric rmse --metric iae --json " + Json().string());
  ASSERT_EQ(chosen.code, 0) << chosen.output;
  const nlohmann::json c = nlohmann::json::parse(ReadText(Json()));
  EXPECT_EQ(c["metrics"], nlohmann::json({"rmse", "iae"}));
  EXPECT_EQ(c["scenarios"][0]["pairs"][0]["paired"].size(), 2u);
}

// compare on a sweep's folder, with the campaign's seed, says what its summary.json says: the
// default metrics are the summary's when the score is iae, and so is the Holm family. Only the
// score's flag (and so its sentence's label) differs, since runs.csv does not say which it was.
TEST_F(CompareCli, ReproducesASweepsSummary) {
  const std::string campaign =
      std::string(build_paths::SourceDir()) + "/tests/cli/data/sweep_campaign.json";
  const fs::path out = dir_ / "sweep";
  const testing::Outcome sweep =
      Eodbench("sweep --campaign " + campaign + " --out " + out.string() + " --jobs 2",
               "EODBENCH_PYTHON=/nonexistent/python3");  // no python: no figures, exit 0
  ASSERT_EQ(sweep.code, 0) << sweep.output;
  const testing::Outcome r =
      Eodbench("compare " + out.string() + " --seed 11 --json " + Json().string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(ReadText(out / "summary.json"));
  const nlohmann::json compared = nlohmann::json::parse(ReadText(Json()));
  ASSERT_EQ(compared["scenarios"].size(), 2u);
  std::size_t blocks = 0;
  for (const nlohmann::json& pair : summary["pairs"]) {
    const nlohmann::json* scenario = nullptr;
    for (const nlohmann::json& s : compared["scenarios"]) {
      if (s["scenario"] == pair["scenario"]) scenario = &s;
    }
    ASSERT_NE(scenario, nullptr);
    const nlohmann::json& other = (*scenario)["pairs"][0];
    EXPECT_EQ(other["a"], pair["a"]);
    ASSERT_EQ(other["paired"].size(), pair["paired"].size());
    for (std::size_t k = 0; k < pair["paired"].size(); ++k) {
      nlohmann::json x = pair["paired"][k], y = other["paired"][k];
      for (const char* key : {"score", "sentence"}) {
        x.erase(key);
        y.erase(key);
      }
      EXPECT_EQ(x, y) << pair["scenario"] << " " << k;
      ++blocks;
    }
  }
  EXPECT_EQ(blocks, 8u);  // 2 scenarios x 1 pair x 4 metrics
}

TEST_F(CompareCli, RefusesAMissingFileNamingIt) {
  const std::string missing = (dir_ / "nowhere.csv").string();
  EXPECT_NE(Refused(missing).find(missing), std::string::npos);
  // A folder without runs.csv: the file it looked for.
  fs::create_directory(dir_ / "empty");
  EXPECT_NE(Refused((dir_ / "empty").string()).find((dir_ / "empty" / "runs.csv").string()),
            std::string::npos);
}

TEST_F(CompareCli, RefusesMalformedCsvNamingTheFileLineAndColumn) {
  std::string text = Runs();
  const fs::path short_row = Write("short.csv", text + "0,9,exp2,pid,1,ok\n");
  EXPECT_NE(Refused(short_row.string())
                .find(short_row.string() + ": line 18: expected 20 cells as in the header, got 6"),
            std::string::npos);
  std::string bad = text;
  bad.replace(bad.find(",ok,0,1.0,"), 10, ",ok,0,x,");
  const fs::path bad_number = Write("bad_number.csv", bad);
  EXPECT_NE(Refused(bad_number.string())
                .find(bad_number.string() +
                      ": line 2, column 'iae_q1': expected a finite number or an empty cell, got "
                      "'x'"),
            std::string::npos);
  const fs::path no_column = Write("no_column.csv", "run,sample,scenario,controller,status\n");
  EXPECT_NE(Refused(no_column.string())
                .find(no_column.string() + ": line 1 (the header): expected a column 'iae_q1'"),
            std::string::npos);
  std::string unnamed = text;
  unnamed.replace(unnamed.find(",exp2,pid,"), 10, ",exp2,,");
  const fs::path no_name = Write("no_name.csv", unnamed);
  EXPECT_NE(
      Refused(no_name.string())
          .find(no_name.string() + ": line 2, column 'controller': expected a name, got none"),
      std::string::npos);
  std::string status = text;
  status.replace(status.find(",ok,"), 4, ",done,");
  const fs::path bad_status = Write("bad_status.csv", status);
  EXPECT_NE(Refused(bad_status.string())
                .find(bad_status.string() + ": line 2, column 'status': expected ok, diverged or "
                                            "invalid, got 'done'"),
            std::string::npos);
}

TEST_F(CompareCli, RefusesUnpairedRowsAndRowsThatCannotBePaired) {
  // abftsmc has no row for sample 7.
  std::string text = Runs();
  text.erase(text.rfind("0,7,exp2,abftsmc"));
  const fs::path unpaired = Write("unpaired.csv", text);
  EXPECT_NE(Refused(unpaired.string())
                .find(unpaired.string() +
                      ": line 16, column 'sample': sample 7 of scenario exp2 has a row for pid but "
                      "none for abftsmc in any input: unpaired rows"),
            std::string::npos);
  // Two files of other draws: their /payload_mass differs on every sample.
  const fs::path pid = Write("pid.csv", Runs(true, false));
  const fs::path other = Write("other.csv", Runs(false, true, 0.25));
  const std::string message = Refused(pid.string() + " " + other.string());
  EXPECT_NE(message.find(other.string() + ": line 2, column '/payload_mass': expected '0.0' as " +
                         pid.string() + " line 2 has"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("cannot be paired"), std::string::npos);
  // The same file twice: every row twice.
  const std::string twice = Refused(pid.string() + " " + pid.string());
  EXPECT_NE(twice.find(pid.string() + ": line 2: a second row for sample 0"), std::string::npos)
      << twice;
  // One controller only: nothing to pair.
  EXPECT_NE(Refused(pid.string()).find("expected rows of at least two controllers"),
            std::string::npos);
}

TEST_F(CompareCli, RefusesAnUnknownOrRepeatedMetric) {
  const fs::path runs = Write("runs.csv", Runs());
  EXPECT_NE(
      Refused(runs.string() + " --metric speed").find("command line: --metric: expected one of"),
      std::string::npos);
  EXPECT_NE(Refused(runs.string() + " --metric iae --metric iae").find("'iae' is given twice"),
            std::string::npos);
}

}  // namespace
}  // namespace eodbench
