// User conditions on output and in a campaign folder, done from the outside as an attacker
// would: each must be exit 2 with one line naming the file (or the option), never exit 3
// ("internal error", which is for bugs) and never exit 0 with a half-written set.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <filesystem>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::Outcome;

class ExitCodes : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("exit_codes"); }
  void TearDown() override {
    for (const fs::path& m : mounts_) ::umount2(m.c_str(), MNT_DETACH);
    fs::remove_all(dir_);
  }
  // A two-run campaign of 0.5 s each.
  fs::path Campaign(const std::string& samples = "2") {
    return testing::WriteText(dir_ / "tiny.json", R"({"scenarios": [")" +
                                                      testing::RepoScenario("exp2") +
                                                      R"("], "controllers": ["pid"],
        "samples": )" + samples + R"(, "seed": 3,
        "set": {"/duration": 0.5, "/reference/table": [{"t": 0, "q": [100, 130, 100]}]},
        "vary": {"/payload_mass": {"uniform": [0, 5]}}})");
  }
  std::string Sweep(const fs::path& out, const std::string& more = "") {
    return "sweep --jobs 1 --campaign " + Campaign().string() + " --out '" + out.string() + "'" +
           more;
  }
  // A tmpfs of `kib` KiB at dir_/name (empty path if it cannot be mounted: not root).
  fs::path Tmpfs(const std::string& name, int kib) {
    const fs::path at = dir_ / name;
    fs::create_directories(at);
    const std::string options = "size=" + std::to_string(kib) + "k";
    if (::mount("tmpfs", at.c_str(), "tmpfs", 0, options.c_str()) != 0) return {};
    mounts_.push_back(at);
    return at;
  }
  fs::path dir_;
  std::vector<fs::path> mounts_;
};

// One line "eodbench: error: ..." naming `what`, exit 2.
void ExpectExit2Naming(const Outcome& r, const std::string& what) {
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("eodbench: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

TEST_F(ExitCodes, AJournalThatIsAFolderOrASymbolicLinkIsExit2) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Eodbench(Sweep(out, " --shard 0/1")).code, 0);  // claims the folder
  fs::create_directory(out / "journal.tsv");
  ExpectExit2Naming(Eodbench(Sweep(out)), (out / "journal.tsv").string());
  fs::remove(out / "journal.tsv");
  fs::create_symlink(dir_ / "elsewhere", out / "journal.tsv");
  ExpectExit2Naming(Eodbench(Sweep(out)), (out / "journal.tsv").string());
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere"));
}

TEST_F(ExitCodes, MergeOfAShardWithoutRowsIsExit2) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Eodbench(Sweep(out, " --shard 0/1")).code, 0);
  fs::remove(out / "shards/0-of-1/rows.csv");
  ExpectExit2Naming(Eodbench("merge --out " + out.string()), "rows.csv");
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
}

// A shard folder 0-of-0 (no sweep --shard makes one) used to be merged into a runs.csv of
// blank rows, then exit 3.
TEST_F(ExitCodes, AShardFolderZeroOfZeroIsExit2AndWritesNothing) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Eodbench(Sweep(out, " --shard 0/1")).code, 0);
  fs::rename(out / "shards/0-of-1", out / "shards/0-of-0");
  ExpectExit2Naming(Eodbench("merge --out " + out.string()), "0-of-0");
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// nlohmann's dump throws on invalid UTF-8 where a path goes into JSON: such arguments are
// refused before anything runs, naming the option.
TEST_F(ExitCodes, ANonUtf8OutputNameIsExit2NamingTheOption) {
  const std::string name = (dir_ / "bad\xff").string();
  ExpectExit2Naming(Eodbench(Sweep(name)), "--out");
  ExpectExit2Naming(Eodbench("run --controller pid --scenario " + testing::RepoScenario("exp2") +
                             " --out '" + name + "'"),
                    "--out");
  ExpectExit2Naming(Eodbench("tables --out '" + name + "'"), "--out");
  ExpectExit2Naming(
      Eodbench("sweep --jobs 1 --campaign " + Campaign().string() + " --out='" + name + "'"),
      "--out");
  EXPECT_FALSE(fs::exists(name));
}

// A plugin library whose path is not UTF-8, given in EODBENCH_PLUGIN_PATH: its path goes into
// the run's provenance JSON (it was exit 3, nlohmann's type_error 316).
TEST_F(ExitCodes, ANonUtf8PluginPathIsExit2NamingTheVariable) {
  const fs::path library = dir_ / "lib\xff.so";
  fs::copy_file(fs::path(build_paths::EodbenchBinary()).parent_path().parent_path() /
                    "tests/libmy_controller.so",
                library);
  const Outcome r = Eodbench("run --controller pid --scenario " + testing::RepoScenario("exp2") +
                                 " --out " + (dir_ / "out").string(),
                             "EODBENCH_PLUGIN_PATH='" + library.string() + "'");
  ExpectExit2Naming(r, "EODBENCH_PLUGIN_PATH: expected valid UTF-8");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(ExitCodes, RenderOutOnAFileOrWithAnOverlongNameIsExit2) {
  const fs::path file = testing::WriteText(dir_ / "file", "x\n");
  const std::string render = "render --controller pid --scenario " + testing::RepoScenario("exp2") +
                             " --sequence 0,1 --out ";
  ExpectExit2Naming(Eodbench(render + file.string()), "--out");
  ExpectExit2Naming(Eodbench(render + (dir_ / std::string(300, 'n')).string()), "--out");
}

// A campaign whose bookkeeping alone exceeds the memory budget: refused at once, before its
// folder exists (it used to claim the folder and die of std::bad_alloc, exit 3).
TEST_F(ExitCodes, ACampaignTooLargeForMemoryIsExit2BeforeTheFolderIsClaimed) {
  const std::string s = testing::RepoScenario("exp1"), t = testing::RepoScenario("exp2"),
                    u = testing::RepoScenario("exp3");
  const fs::path campaign = testing::WriteText(
      dir_ / "huge.json", R"({"scenarios": [")" + s + R"(", ")" + t + R"(", ")" + u + R"("],
      "controllers": ["pid", "rcsmc", "abftsmc", "ctpd"], "samples": 10000000, "seed": 3,
      "vary": {"/payload_mass": {"uniform": [0, 5]}}})");
  const fs::path out = dir_ / "out";
  const Outcome r = Eodbench("sweep --campaign " + campaign.string() + " --out " + out.string());
  ExpectExit2Naming(r, "huge.json: samples: 120000000 runs");
  EXPECT_FALSE(fs::exists(out));
}

// A full disk when the summaries are written: exit 2 naming the file, and neither runs.csv nor
// the summaries are in place (they are one set); the journal stays for the next sweep.
TEST_F(ExitCodes, AFullDiskAtTheSummaryIsExit2AndLeavesNoHalfSet) {
  const fs::path disk = Tmpfs("disk", 20);
  if (disk.empty()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  const fs::path out = disk / "out";
  ExpectExit2Naming(Eodbench(Sweep(out)), "No space left on device");
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "summary.md"));
  EXPECT_TRUE(fs::exists(out / "journal.tsv"));
}

// Room for the data but not for the figures: exit 2 naming the figures (it was exit 0), with
// runs.csv and both summaries complete; a sweep with room again finishes the folder.
TEST_F(ExitCodes, AFullDiskAtTheFiguresIsExit2WithTheDataComplete) {
  const fs::path disk = Tmpfs("disk", 48);
  if (disk.empty()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  const fs::path out = disk / "out";
  const Outcome r = Eodbench(Sweep(out));
  if (r.output.find("no figures") != std::string::npos) GTEST_SKIP() << "no matplotlib";
  ExpectExit2Naming(r, (out / "figures").string());
  EXPECT_NE(r.output.find("runs.csv and the summary are complete"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "runs.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  EXPECT_FALSE(fs::exists(out / "figures"));
}

// A full disk while the shard's rows are written (StreamedFile): exit 2 naming rows.csv.
TEST_F(ExitCodes, AFullDiskAtAShardsRowsIsExit2) {
  const fs::path disk = Tmpfs("disk", 8);
  if (disk.empty()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  const Outcome r = Eodbench(Sweep(disk / "out", " --shard 0/1"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(disk / "out/shards/0-of-1/complete.json"));
}

// A full disk while runs are appended to the journal (forty short runs into 8 KiB): exit 2
// naming the journal; it used to be an internal error.
TEST_F(ExitCodes, AFullDiskAtAJournalAppendIsExit2NamingTheJournal) {
  const fs::path disk = Tmpfs("disk", 8);
  if (disk.empty()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  const fs::path campaign = testing::WriteText(
      dir_ / "forty.json",
      R"({"scenarios": [")" + testing::RepoScenario("exp2") + R"("], "controllers": ["pid"],
      "samples": 40, "seed": 3,
      "set": {"/duration": 0.1, "/reference/table": [{"t": 0, "q": [100, 130, 100]}]},
      "vary": {"/payload_mass": {"uniform": [0, 5]}}})");
  const fs::path out = disk / "out";
  const Outcome r =
      Eodbench("sweep --jobs 2 --campaign " + campaign.string() + " --out " + out.string());
  ExpectExit2Naming(r, (out / "journal.tsv").string() + ": cannot append a row");
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
}

// render --video into a read-only file system: refused before anything runs (a stand-in
// ffmpeg on PATH, since the check is made only when ffmpeg is there).
TEST_F(ExitCodes, RenderVideoOnAReadOnlyFileSystemIsExit2) {
  const fs::path disk = Tmpfs("ro", 64);
  if (disk.empty()) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  ASSERT_EQ(::mount("tmpfs", disk.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=64k"), 0);
  const fs::path bin = dir_ / "bin";
  fs::create_directories(bin);
  testing::WriteText(bin / "ffmpeg", "#!/bin/sh\nexit 0\n");
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const Outcome r = Eodbench("render --controller pid --scenario " + testing::RepoScenario("exp2") +
                                 " --video " + (disk / "v.mp4").string(),
                             "PATH=" + bin.string() + ":/usr/bin:/bin");
  ExpectExit2Naming(r, "--video");
  EXPECT_NE(r.output.find("Read-only file system"), std::string::npos) << r.output;
}

// A file system out of inodes when a shard's folder is made (std::filesystem's
// create_directories): exit 2 naming the folder and the OS reason; it was exit 3.
TEST_F(ExitCodes, NoRoomForAShardsFolderIsExit2NamingIt) {
  const fs::path at = dir_ / "inodes";
  fs::create_directories(at);
  if (::mount("tmpfs", at.c_str(), "tmpfs", 0, "size=64k,nr_inodes=4") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  }
  mounts_.push_back(at);
  const Outcome r = Eodbench(Sweep(at / "out", " --shard 0/1"));
  ExpectExit2Naming(r, (at / "out/shards/0-of-1").string() + ": No space left on device");
}

// A memory limit (ulimit -v) below what a campaign within the budget needs: exit 2 saying so,
// before the folder is claimed (it was std::bad_alloc, exit 3, with the folder claimed).
TEST_F(ExitCodes, OutOfMemoryIsExit2AndLeavesNoFolder) {
  const fs::path campaign = testing::WriteText(
      dir_ / "large.json", R"({"scenarios": [")" + testing::RepoScenario("exp1") + R"("],
      "controllers": ["pid", "rcsmc", "abftsmc", "ctpd"], "samples": 10000000, "seed": 3,
      "vary": {"/payload_mass": {"uniform": [0, 5]}}})");
  const fs::path out = dir_ / "out";
  const Outcome r =
      testing::Shell("ulimit -v 1500000; " + std::string(build_paths::EodbenchBinary()) +
                     " sweep --jobs 1 --campaign " + campaign.string() + " --out " + out.string() +
                     " 2>&1 < /dev/null");
  if (r.output.find("Sanitizer") != std::string::npos) GTEST_SKIP() << "a sanitizer's build";
  ExpectExit2Naming(r, "out of memory");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace eodbench
