// A plugin law that throws in its noexcept Update, crashes, calls exit(0) or never returns
// (tests/plugin/bad_plugin.cc, from t = 0.5 s on) is contained: `run` says so in one line with
// exit 2, `sweep` makes its runs "crashed" or "timed_out" rows and completes, a resume keeps
// them, and `conform` fails its throwing check. The hang is ended by a small --run-timeout.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

struct Fault {
  std::string name;     // the test's
  std::string library;  // the plugin
  std::string law;
  std::string status;   // runs.csv's
  std::string account;  // what `run` and the row's reason say after the law's name
};

void PrintTo(const Fault& f, std::ostream* os) { *os << f.name; }

// A crash and an exit are told apart by the signal or the exit status, which a sanitizer build
// changes (its handler reports a SEGV and exits 1): the test asks for what both builds share.
std::vector<Fault> Faults() {
  return {
      {"Throws", BAD_PLUGIN_update_throws, "bad_throw", "crashed",
       "threw in Update at t = 0.5 s: the law's own Update failed"},
      {"Crashes", BAD_PLUGIN_update_crashes, "bad_crash", "crashed", "in Update at t = 0.5 s"},
      {"Exits", BAD_PLUGIN_update_exits, "bad_exit", "crashed", "in Update at t = 0.5 s"},
      {"Hangs", BAD_PLUGIN_update_hangs, "bad_hang", "timed_out",
       "overran the run's deadline of 1 s of wall time at t = 0.5 s of its 20 s"},
  };
}

class ContainedLaw : public ::testing::TestWithParam<Fault> {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("contained_" + GetParam().name); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Plugin() const { return "--plugin " + GetParam().library + " "; }
  fs::path dir_;
};

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST_P(ContainedLaw, RunExitsTwoWithOneLineNamingTheLaw) {
  const Fault& f = GetParam();
  const testing::Outcome r =
      Eodbench(Plugin() + "run --run-timeout 1 --scenario " + testing::RepoScenario("exp2") +
               " --controller " + f.law + " --out " + dir_.string());
  EXPECT_EQ(r.code, 2) << r.output;
  // The last line (a sanitizer build's handlers may report a crash or an exit before it).
  const std::vector<std::string> lines = Lines(r.output);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().rfind("eodbench: error: law '" + f.law + "' ", 0), 0u) << r.output;
  EXPECT_NE(lines.back().find(f.account), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  if (f.name == "Throws" || f.name == "Hangs") {
    EXPECT_EQ(lines.size(), 1u) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / ("exp2-" + f.law + ".json")));
}

TEST_P(ContainedLaw, SweepRecordsItsRowsCompletesAndAResumeKeepsThem) {
  const Fault& f = GetParam();
  const fs::path campaign = dir_ / "campaign.json";
  fs::create_directories(dir_);
  std::ofstream(campaign) << R"({"scenarios": [")" << testing::RepoScenario("exp2")
                          << R"("], "controllers": ["pid", ")" << f.law << R"("],
    "samples": 2, "seed": 1, "vary": {"/payload_mass": {"uniform": [0, 5]}}})";
  const std::string sweep = Plugin() + "sweep --jobs 2 --run-timeout 1 --campaign " +
                            campaign.string() + " --out " + (dir_ / "out").string();
  testing::Outcome r = Eodbench(sweep);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs (0 already done, 4 run now on 2 worker processes)"),
            std::string::npos)
      << r.output;
  const std::string runs = Read(dir_ / "out" / "runs.csv");
  const std::vector<std::string> rows = Lines(runs);
  ASSERT_EQ(rows.size(), 5u) << runs;
  for (size_t k = 1; k < rows.size(); ++k) {
    const bool bad = k % 2 == 0;  // runs 1 and 3 are the plugin law's
    const std::string cell = "," + (bad ? f.law : "pid") + ",";
    EXPECT_NE(rows[k].find(cell), std::string::npos) << rows[k];
    const std::string status = "," + (bad ? f.status + ",1," : std::string("ok,"));
    EXPECT_NE(rows[k].find(status), std::string::npos) << rows[k];
    if (bad) {
      EXPECT_NE(rows[k].find("law '" + f.law + "' "), std::string::npos) << rows[k];
      EXPECT_NE(rows[k].find(f.account), std::string::npos) << rows[k];
    }
  }
  // Complete: the summary counts the law's runs as failures, and the journal is gone.
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "journal.tsv"));
  const std::string summary = Read(dir_ / "out" / "summary.md");
  EXPECT_NE(summary.find(f.law), std::string::npos);

  r = Eodbench(sweep);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs (4 already done, 0 run now"), std::string::npos) << r.output;
  EXPECT_EQ(Read(dir_ / "out" / "runs.csv"), runs);
}

TEST_P(ContainedLaw, ConformFailsTheThrowingCheckAndRunsNoCheckAfterIt) {
  const Fault& f = GetParam();
  // At 1 ms the 1000 samples of the check reach t = 0.5 s; the hang is stopped 3 s in.
  const testing::Outcome r = Eodbench(Plugin() + "conform --period 0.001");
  EXPECT_EQ(r.code, 1) << r.output;
  const std::string row = "| " + f.law + " | throwing | FAIL | ";
  const size_t at = r.output.find(row);
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
  EXPECT_NE(line.find("in Update at t = 0.5 s"), std::string::npos) << line;
  EXPECT_NE(r.output.find("| " + f.law + " | clamping | FAIL | not run: "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("| " + f.law + " | defaults | pass |"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(EveryFault, ContainedLaw, ::testing::ValuesIn(Faults()),
                         [](const auto& info) { return info.param.name; });

// Without a plugin, --isolate runs the verb in a watched child too, and a law that behaves
// gives the same output as without it.
TEST(ContainedRun, IsolateGivesTheSameRunAsInProcess) {
  const std::string run = "run --scenario " + testing::RepoScenario("exp2") + " --controller pid";
  const testing::Outcome plain = Eodbench(run);
  const testing::Outcome isolated = Eodbench(run + " --isolate");
  ASSERT_EQ(plain.code, 0) << plain.output;
  ASSERT_EQ(isolated.code, 0) << isolated.output;
  // The same metrics (the wall time at the end of the line differs).
  EXPECT_EQ(plain.output.substr(0, plain.output.find("  (")),
            isolated.output.substr(0, isolated.output.find("  (")));
}

}  // namespace
}  // namespace eodbench
