// Small hostile-input findings on the command line, each checked from the outside: what an
// interrupt leaves, what a resume with --traces says, the modes of a campaign folder, and
// messages that give the value as typed with what was expected, printed before any output.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::Outcome;

std::string SmallCampaign() {
  return std::string(build_paths::SourceDir()) + "/tests/bench/data/small_campaign.json";
}

class SmallFindings : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("small_findings"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// Ctrl-C during `tables --traces DIR` leaves no DIR (nor --out) behind: the folders it made
// for its outputs go with the staging folder in them.
TEST_F(SmallFindings, InterruptedTablesLeavesNoEmptyTracesFolder) {
  const fs::path scenario = testing::WriteText(
      dir_ / "long.json", testing::ScenarioWith("\"name\": \"long\", \"duration\": 600"));
  const Outcome r =
      testing::Shell("/usr/bin/timeout -s INT 1.5 " + std::string(build_paths::EodbenchBinary()) +
                     " tables --controllers pid --scenarios " + scenario.string() + " --out " +
                     (dir_ / "out").string() + " --traces " + (dir_ / "traces").string() + " 2>&1");
  ASSERT_EQ(r.code, 124) << "expected the run to be interrupted: " << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "traces"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// A folder swept without --traces, resumed with it: the sweep says on stderr that the runs
// finished before have no trace (it does not run them again for one), and ends with exit 0.
// The figures folder has the mode of any new folder (0777 & ~umask), not its staging 0700.
TEST_F(SmallFindings, ResumeWithTracesSaysWhichRunsHaveNoneAndFiguresAreWorldReadable) {
  const fs::path out = dir_ / "campaign";
  Outcome r =
      testing::Shell("umask 022 && " + std::string(build_paths::EodbenchBinary()) +
                     " sweep --campaign " + SmallCampaign() + " --out " + out.string() + " 2>&1");
  ASSERT_EQ(r.code, 0) << r.output;
  if (fs::exists(out / "figures")) {
    struct stat st {};
    ASSERT_EQ(::stat((out / "figures").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0755u);
  } else {
    ADD_FAILURE() << "no figures (python3-matplotlib is a test dependency): " << r.output;
  }
  r = Eodbench("sweep --traces --campaign " + SmallCampaign() + " --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("eodbench sweep: 20 of the runs finished before have no trace (swept "
                          "without --traces)"),
            std::string::npos)
      << r.output;
}

// A refused --controller is refused before the table's header is printed.
TEST_F(SmallFindings, ConformRefusesANameBeforePrintingAnything) {
  for (const char* names : {"--controller nope", "--controller pid --controller replay"}) {
    const Outcome r = Eodbench(std::string("conform ") + names);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_EQ(r.output.find("| law |"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
}

// A verb that runs only closed-loop laws lists only those when it refuses a name, and says why
// it refuses replay.
TEST_F(SmallFindings, ClosedLoopVerbsListOnlyClosedLoopLaws) {
  Outcome r = Eodbench("conform --controller nope");
  EXPECT_NE(r.output.find("--controller: unknown controller 'nope'; expected one of pid, "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("replay"), std::string::npos) << r.output;
  r = Eodbench("conform --controller replay");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'replay' plays a voltage schedule, not a closed-loop law; expected "
                          "one of pid, "),
            std::string::npos)
      << r.output;
  r = Eodbench("sensitivity --controllers pid,replay --out " + (dir_ / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--controllers: 'replay' plays a voltage schedule"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// A bound or start that is not a finite number is refused with the text as typed and the
// parameter's range, not as JSON's "null".
TEST_F(SmallFindings, TuneRefusesANonFiniteBoundAsTyped) {
  Outcome r = Eodbench("tune --controller pid --budget 2 --bound kp=nan:10");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("command line: --bound: expected a number in ["), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(", got 'nan' in 'kp=nan:10'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("null"), std::string::npos) << r.output;
  r = Eodbench("tune --controller pid --budget 2 --start kp=inf");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(", got 'inf' in 'kp=inf'"), std::string::npos) << r.output;
}

// replay (a law that plays a voltage schedule) is refused where it cannot be used with a list
// that leaves it out and a reason: tune has nothing to tune in it, a scenario's "controllers"
// has no parameters to give it.
TEST_F(SmallFindings, ReplayIsRefusedWithAListWithoutItAndWhy) {
  Outcome r = Eodbench("tune --controller replay --budget 2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("command line: --controller: 'replay' has no tuning box: nothing to "
                          "tune; expected one of pid, "),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find(", replay"), std::string::npos) << r.output;
  const fs::path scenario = testing::WriteText(
      dir_ / "s.json", testing::ScenarioWith("\"controllers\": {\"replay\": {}}"));
  r = Eodbench("run --controller pid --scenario " + scenario.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("controllers.replay: unknown controller 'replay'; expected one of pid, "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(replay has no parameters)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(", replay"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace eodbench
