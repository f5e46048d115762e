// The eodbench binary as a user meets it: exit codes, messages, nothing half-written.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace eodbench {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code;
  std::string output;  // stdout and stderr together
};

Outcome Eodbench(const std::string& arguments) {
  const std::string command = std::string(EODBENCH_BINARY) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), output};
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("eodbench_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string Scenario(const std::string& name) const {
    return std::string(EODBENCH_SOURCE_DIR) + "/scenarios/" + name + ".json";
  }
  // Nothing written: the output folder is absent or empty.
  bool Empty() const { return !fs::exists(dir_ / "out") || fs::is_empty(dir_ / "out"); }
  fs::path dir_;
};

// A valid scenario with one field replaced; `model` points at the repo's MJCF.
std::string ScenarioWith(const std::string& key_value) {
  std::string base = std::string("{\"model\": \"") + EODBENCH_SOURCE_DIR +
                     "/models/eod3.xml\", \"duration\": 1, \"initial_pose\": [90, 120, 90], "
                     "\"reference\": {\"type\": \"steps\", \"table\": [{\"t\": 0, \"q\": [100, 130, 100]}]}";
  return base + (key_value.empty() ? "" : ", " + key_value) + "}";
}

TEST_F(Cli, ReplayWritesATraceStartingAtTheInitialState) {
  const fs::path voltages = Write("v.csv", "t,u1,u2,u3\n0,12,0,0\n0.5,0,0,0\n");
  const fs::path trace = dir_ / "out" / "trace.csv";
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --voltages " +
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
  const Outcome r = Eodbench("run --scenario " + (dir_ / "nope.json").string() + " --controller replay");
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
  EXPECT_NE(r.output.find("control_period: expected a whole multiple of timestep"), std::string::npos)
      << r.output;
}

TEST_F(Cli, UnknownKeyIsRejectedListingKnownOnes) {
  const fs::path s = Write("typo.json", ScenarioWith("\"durtion\": 3"));
  const Outcome r = Eodbench("run --scenario " + s.string() + " --controller replay");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("durtion: unknown key; known keys here are:"), std::string::npos) << r.output;
}

TEST_F(Cli, BrokenVoltageFileNamesLineAndColumn) {
  const fs::path v = Write("v.csv", "t,u1,u2,u3\n0,1,2,3\n0.5,1,x,3\n");
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --voltages " +
                        v.string() + " --trace " + (dir_ / "out" / "t.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("v.csv: line 3, column 'u2': expected a finite number, got 'x'"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(Empty());
}

TEST_F(Cli, VoltageFileWithoutAColumnNamesIt) {
  const fs::path v = Write("v.csv", "t,u1,u3\n0,1,3\n");
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --voltages " + v.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("column 'u2'"), std::string::npos) << r.output;
}

TEST_F(Cli, MissingVoltageFileNamesIt) {
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --voltages " +
                        (dir_ / "absent.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("absent.csv: no such file"), std::string::npos) << r.output;
}

TEST_F(Cli, UnknownControllerListsTheValidOnes) {
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") + " --controller lqr");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown controller 'lqr'; expected one of"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("replay"), std::string::npos);
}

TEST_F(Cli, UnknownFlagIsExitTwo) {
  const Outcome r = Eodbench("run --scenario " + Scenario("exp2") + " --controller replay --bogus 1");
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
