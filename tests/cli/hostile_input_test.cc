// Inputs built to make eodbench hang or crawl, from the outside: each must end (in well under
// the 120 s after which testing::Eodbench kills a run) with a result or exit 2 naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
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

// A two-run campaign of 0.5 s each, in the test's folder.
fs::path TinyCampaign(const fs::path& dir) {
  return testing::WriteText(
      dir / "tiny.json",
      R"({"scenarios": [")" + testing::RepoScenario("exp2") + R"("], "controllers": ["pid"],
      "samples": 2, "seed": 3,
      "set": {"/duration": 0.5, "/reference/table": [{"t": 0, "q": [100, 130, 100]}]},
      "vary": {"/payload_mass": {"uniform": [0, 5]}}})");
}

// A FIFO where a sweep keeps its journal (DIR/journal.tsv, or a shard's), and where merge reads
// a shard's rows (DIR/shards/K-of-N/rows.csv): each is refused, exit 2 with one line naming it,
// where an open() of it used to wait forever for a writer.
TEST_F(HostileInput, AFifoInACampaignFolderIsRefusedNotWaitedOn) {
  const fs::path campaign = TinyCampaign(dir_);
  const fs::path out = dir_ / "results";
  const std::string sweep = "sweep --campaign " + campaign.string() + " --out " + out.string();
  ASSERT_EQ(Eodbench(sweep + " --shard 0/2").code, 0);

  const fs::path shard_journal = out / "shards" / "1-of-2" / "journal.tsv";
  fs::create_directories(shard_journal.parent_path());
  ASSERT_EQ(::mkfifo(shard_journal.c_str(), 0644), 0);
  testing::Outcome r = Eodbench(sweep + " --shard 1/2");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(shard_journal.string() + ": expected a regular file, found a FIFO"),
            std::string::npos)
      << r.output;
  fs::remove(shard_journal);
  ASSERT_EQ(Eodbench(sweep + " --shard 1/2").code, 0);

  const fs::path rows = out / "shards" / "0-of-2" / "rows.csv";
  fs::remove(rows);
  ASSERT_EQ(::mkfifo(rows.c_str(), 0644), 0);
  r = Eodbench("merge --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(rows.string() + ": expected a regular file, found a FIFO"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));

  // The one-machine journal, in a folder this campaign already claimed.
  const fs::path journal = out / "journal.tsv";
  ASSERT_EQ(::mkfifo(journal.c_str(), 0644), 0);
  r = Eodbench(sweep);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(journal.string() + ": expected a regular file, found a FIFO"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace
}  // namespace eodbench
