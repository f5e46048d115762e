// Inputs built to make eodbench hang or crawl, from the outside: each must end (in well under
// the 120 s after which testing::Eodbench kills a run) with a result or exit 2 naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("hostile_input"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A 46 MB scenario whose reference is a table of 1,000,000 rows (within the 64 MiB input cap):
// its JSON is parsed in one linear pass. Parsing it rescanned each row's parent array once
// per row (quadratic), and the run did not end in 120 s.
TEST_F(HostileInput, AMillionRowReferenceTableIsReadInLinearTime) {
  std::string text = R"({"model": ")" + std::string(build_paths::SourceDir()) +
                     R"(/models/eod3.xml", "duration": 0.05, "initial_pose": [90, 120, 90],
                     "reference": {"type": "steps", "table": [)";
  char row[96];
  for (int k = 0; k < 1000000; ++k) {
    std::snprintf(row, sizeof row, "%s{\"t\": %.8f, \"q\": [%d.25, %d.5, %d.125]}",
                  k == 0 ? "" : ",\n", k * 1e-8, 90 + k % 40, 120 + k % 30, 90 + k % 50);
    text += row;
  }
  text += "]}}\n";
  const fs::path scenario = testing::WriteText(dir_ / "long.json", text);
  const testing::Outcome r = Eodbench("run --controller pid --scenario " + scenario.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("long-pid: ok"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace eodbench
