// The eodbench binary as a user meets it: exit codes, messages, nothing half-written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "bench/catalog/control_laws.h"
#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

using testing::Eodbench;
using testing::Outcome;
using testing::ScenarioWith;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("eodbench_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string Scenario(const std::string& name) const {
    return std::string(build_paths::SourceDir()) + "/scenarios/" + name + ".json";
  }
  // Nothing written: the output folder is absent or empty.
  bool Empty() const { return !fs::exists(dir_ / "out") || fs::is_empty(dir_ / "out"); }
  fs::path dir_;
};

TEST_F(Cli, ReplayWritesATraceStartingAtTheInitialState) {
  const fs::path voltages = Write("v.csv", "t,u1,u2,u3\n0,12,0,0\n0.5,0,0,0\n");
  const fs::path trace = dir_ / "out" / "trace.csv";
  const Outcome r =
      Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --voltages " +
               voltages.string() + " --trace " + trace.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(trace);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header.rfind("t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3", 0), 0u);
  EXPECT_EQ(first.rfind("0,100,130,100,90,", 0), 0u) << first;
  size_t rows = 1;
  std::string line;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 20001u);  // 20 s at 1 ms, both ends
}

TEST_F(Cli, MissingScenarioFileIsExitTwoNamingTheFile) {
  const Outcome r =
      Eodbench("run --scenario " + (dir_ / "nope.json").string() + " --controller replay");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("nope.json"), std::string::npos) << r.output;
}

TEST_F(Cli, BrokenScenarioJsonNamesLine) {
  const fs::path s = Write("broken.json", "{\n  \"duration\": 3,\n  oops\n}\n");
  const Outcome r = Eodbench("run --scenario " + s.string() + " --controller replay");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("broken.json: line 3"), std::string::npos) << r.output;
}

TEST_F(Cli, OutOfRangeFieldNamesFieldAndExpectation) {
  const fs::path s = Write("bad.json", ScenarioWith("\"payload_mass\": -1"));
  const Outcome r = Eodbench("run --scenario " + s.string() + " --controller replay --trace " +
                             (dir_ / "out" / "t.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.json: payload_mass: expected a number in [0, 50] kg, got -1"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(Empty());
}

TEST_F(Cli, ControlPeriodMustBeAWholeMultipleOfTheTimestep) {
  const fs::path s = Write("ratio.json", ScenarioWith("\"control_period\": 0.0015"));
  const Outcome r = Eodbench("run --scenario " + s.string() + " --controller replay");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("control_period: expected a whole multiple of timestep"),
            std::string::npos)
      << r.output;
}

TEST_F(Cli, UnknownKeyIsRejectedListingKnownOnes) {
  const fs::path s = Write("typo.json", ScenarioWith("\"durtion\": 3"));
  const Outcome r = Eodbench("run --scenario " + s.string() + " --controller replay");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("durtion: unknown key; known keys here are:"), std::string::npos)
      << r.output;
}

TEST_F(Cli, BrokenVoltageFileNamesLineAndColumn) {
  const fs::path v = Write("v.csv", "t,u1,u2,u3\n0,1,2,3\n0.5,1,x,3\n");
  const Outcome r =
      Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --voltages " +
               v.string() + " --trace " + (dir_ / "out" / "t.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("v.csv: line 3, column 'u2': expected a finite number, got 'x'"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(Empty());
}

TEST_F(Cli, VoltageFileWithoutAColumnNamesIt) {
  const fs::path v = Write("v.csv", "t,u1,u3\n0,1,3\n");
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") +
                             " --controller replay --voltages " + v.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("column 'u2'"), std::string::npos) << r.output;
}

TEST_F(Cli, MissingVoltageFileNamesIt) {
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") +
                             " --controller replay --voltages " + (dir_ / "absent.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("absent.csv: no such file"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownControllerListsTheValidOnes) {
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") + " --controller lqr");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown controller 'lqr'; expected one of"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("replay"), std::string::npos);
}

// --list-laws --json is the catalog as the figure scripts read it: every law once, in report
// order, with the label and colour the reports use and replay marked as needing a schedule.
TEST_F(Cli, ListLawsJsonIsTheCatalog) {
  const Outcome r = Eodbench("--list-laws --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json laws = nlohmann::json::parse(r.output)["laws"];
  ASSERT_EQ(laws.size(), Catalog().size());
  for (size_t k = 0; k < laws.size(); ++k) {
    const LawEntry& entry = Catalog()[k];
    EXPECT_EQ(laws[k]["name"], entry.law.name);
    EXPECT_EQ(laws[k]["label"], entry.Label());
    EXPECT_EQ(laws[k]["needs_schedule"], entry.needs_schedule);
    EXPECT_EQ(laws[k]["tuning"].size(), entry.tuning.size());
  }
  EXPECT_EQ(laws[0]["name"], "pid");
  EXPECT_EQ(laws[0]["colour"], "#d62728");
  EXPECT_EQ(laws[2]["paper"], "proposed");
  EXPECT_EQ(laws[3]["paper"], "none");
  EXPECT_EQ(laws[4]["name"], "replay");
  EXPECT_TRUE(laws[4]["colour"].is_null());
  EXPECT_TRUE(laws[4]["needs_schedule"].get<bool>());
}

TEST_F(Cli, NoVerbAndNoListIsExitTwo) {
  const Outcome r = Eodbench("");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("subcommand"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownFlagIsExitTwo) {
  const Outcome r =
      Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --bogus 1");
  EXPECT_EQ(r.code, 2);
}

TEST_F(Cli, EveryVerbHasHelp) {
  for (const char* verb : {"run", "metrics"}) {
    const Outcome r = Eodbench(std::string(verb) + " --help");
    EXPECT_EQ(r.code, 0) << verb;
    EXPECT_NE(r.output.find("--"), std::string::npos) << verb;
  }
}

}  // namespace
}  // namespace eodbench

namespace eodbench {
namespace {

// Ctrl-C at any moment leaves either nothing or the complete file, never a half-written one
// or a stray temporary. The signal lands at different points of the run (simulating,
// formatting, writing) on different machines; the property holds at every one of them.
TEST(Interrupt, CtrlCLeavesNoHalfWrittenFile) {
  const fs::path dir = testing::ScratchFolder("interrupt");
  const fs::path scenario =
      testing::WriteText(dir / "long.json", testing::ScenarioWith("\"duration\": 120"));
  const fs::path voltages = testing::WriteText(dir / "v.csv", "t,u1,u2,u3\n0,6,3,-2\n");
  for (const char* delay : {"0.3", "0.6", "0.9", "1.2"}) {
    const fs::path trace = dir / "out" / "trace.csv";
    fs::remove_all(dir / "out");
    const std::string command =
        "timeout -s INT " + std::string(delay) + " " + build_paths::EodbenchBinary() +
        " run --scenario " + scenario.string() + " --controller replay --voltages " +
        voltages.string() + " --trace " + trace.string() + " > /dev/null 2>&1";
    std::system(command.c_str());
    if (fs::exists(dir / "out")) {
      for (const auto& entry : fs::directory_iterator(dir / "out")) {
        EXPECT_EQ(entry.path(), trace) << "stray file after SIGINT at " << delay << " s";
      }
    }
    if (fs::exists(trace)) {
      // Complete: header + 120001 rows, the last at t = 120.
      std::ifstream in(trace);
      size_t lines = 0;
      std::string line, last;
      while (std::getline(in, line)) {
        ++lines;
        last = line;
      }
      EXPECT_EQ(lines, 120002u);
      EXPECT_EQ(last.rfind("120,", 0), 0u);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eodbench

namespace eodbench {
namespace {

// A model that fails inside MuJoCo at run time (tests/cli/data/stack_overflow.xml: mju_error
// "Stack overflow" on the first step). MuJoCo's default handler printed "Press Enter to exit",
// waited on stdin, wrote MUJOCO_LOG.TXT into the working folder and exited 1 ("a check
// failed"); now it is exit 2 with MuJoCo's message, and nothing else happens.
class MujocoRuntimeError : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchFolder("mujoco_runtime_error");
    testing::WriteText(
        dir_ / "fails.json",
        testing::ScenarioWith("\"model\": \"" + std::string(build_paths::SourceDir()) +
                              "/tests/cli/data/stack_overflow.xml\", "
                              "\"initial_pose\": [0, -60, 0]"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs in the scratch folder, where MuJoCo would put its log.
  Outcome InScratch(const std::string& arguments) const {
    return testing::Shell("cd " + dir_.string() + " && timeout -k 5 120 " +
                          build_paths::EodbenchBinary() + " " + arguments + " 2>&1 < /dev/null");
  }
  void ExpectRefused(const Outcome& r) const {
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("Stack overflow"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("Press Enter"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
    EXPECT_FALSE(fs::exists(dir_ / "out" / "tables.json"));
  }
  fs::path dir_;
};

TEST_F(MujocoRuntimeError, RunIsExitTwoWithMujocosMessage) {
  const Outcome r = InScratch("run --controller pid --scenario fails.json --trace out/t.csv");
  ExpectRefused(r);
  EXPECT_NE(r.output.find("fails.json: model: MuJoCo stopped the simulation"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "t.csv"));
}

TEST_F(MujocoRuntimeError, TablesIsExitTwoWithMujocosMessage) {
  ExpectRefused(InScratch("tables --controllers pid --paper " +
                          std::string(build_paths::SourceDir()) +
                          "/reports/paper.json --scenarios fails.json --out out"));
}

TEST_F(MujocoRuntimeError, TheSameModelRunsWhereItHasNoContact) {
  testing::WriteText(
      dir_ / "level.json",
      testing::ScenarioWith("\"model\": \"" + std::string(build_paths::SourceDir()) +
                            "/tests/cli/data/stack_overflow.xml\", "
                            "\"initial_pose\": [0, 0, 0], \"reference\": {\"type\": "
                            "\"steps\", \"table\": [{\"t\": 0, \"q\": [0, 0, 0]}]}"));
  const Outcome r = InScratch("run --controller pid --scenario level.json");
  EXPECT_EQ(r.code, 0) << r.output;
}

// A run's memory is estimated before it starts; 600 s at 1e-5 s (legal) would need about 15 GiB
// for the trace alone and was found out only when that allocation failed, minutes in.
// (Without a sanitizer the run is also held to 8 GB of address space, so that a regression
// fails quickly instead of filling the machine's memory.)
std::string AddressSpaceLimit() {
#if defined(__SANITIZE_ADDRESS__)
  return "";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return "";
#else
  return "ulimit -v 8000000; ";
#endif
#else
  return "ulimit -v 8000000; ";
#endif
}

TEST(MemoryBudget, RunTooLargeForTheBudgetIsRefusedUpFront) {
  const fs::path dir = testing::ScratchFolder("memory_budget_run");
  const fs::path scenario = testing::WriteText(
      dir / "huge.json", testing::ScenarioWith("\"duration\": 600, \"timestep\": 1e-5"));
  const Outcome r =
      testing::Shell(AddressSpaceLimit() + "timeout 60 " + build_paths::EodbenchBinary() +
                     " run --controller pid --scenario " + scenario.string() + " 2>&1 < /dev/null");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("huge.json: duration, timestep: a run of 600 s at 1e-05 s keeps "
                          "60000001 rows"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("over the memory budget of 4 GiB"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(MemoryBudget, TablesCountsTheJobsRunningAtOnce) {
  const fs::path dir = testing::ScratchFolder("memory_budget_tables");
  // 2 scenarios x 4 controllers of 600 s at 1 ms with their traces: 8 runs of about 0.9 GiB.
  const fs::path one =
      testing::WriteText(dir / "long1.json", testing::ScenarioWith("\"duration\": 600"));
  const fs::path two =
      testing::WriteText(dir / "long2.json", testing::ScenarioWith("\"duration\": 600"));
  const Outcome r =
      Eodbench("tables --jobs 8 --paper " + std::string(build_paths::SourceDir()) +
               "/reports/paper.json --scenarios " + one.string() + " " + two.string() + " --out " +
               (dir / "out").string() + " --traces " + (dir / "traces").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("at once need"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("or --jobs "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// Files saved by editors and spreadsheets may start with a UTF-8 byte-order mark.
TEST(ByteOrderMark, ScenarioAndVoltagesWithABomAreAccepted) {
  const fs::path dir = testing::ScratchFolder("bom");
  const std::string bom = "\xEF\xBB\xBF";
  const fs::path scenario = testing::WriteText(dir / "s.json", bom + testing::ScenarioWith(""));
  const fs::path voltages = testing::WriteText(dir / "v.csv", bom + "t,u1,u2,u3\n0,1,2,3\n");
  const Outcome r = Eodbench("run --controller replay --scenario " + scenario.string() +
                             " --voltages " + voltages.string());
  EXPECT_EQ(r.code, 0) << r.output;
  fs::remove_all(dir);
}

TEST(Jobs, MoreJobsThanRunsSaysHowManyThreadsItUses) {
  const fs::path dir = testing::ScratchFolder("jobs");
  const fs::path scenario = testing::WriteText(dir / "s.json", testing::ScenarioWith(""));
  const Outcome r = Eodbench(
      "tables --jobs 64 --controllers pid --paper " + std::string(build_paths::SourceDir()) +
      "/reports/paper.json --scenarios " + scenario.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("on 1 thread (--jobs 64 asks for more than the 1 run)"),
            std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eodbench
