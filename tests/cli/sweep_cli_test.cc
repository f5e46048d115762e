// eodbench sweep and merge from the outside: the same files for any --jobs, resumption after
// SIGKILL at any moment, shards merged into the one-machine result, and bad input refused.
// A finished sweep spends most of its time in the figure script: a test sweeps the one-machine
// reference only if it compares with it, and SIGKILLs one folder's sweeps again and again.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

// The campaign the sweeps run: 20 runs of 3 s, some settling and some failing.
std::string Campaign() {
  return std::string(build_paths::SourceDir()) + "/tests/cli/data/sweep_campaign.json";
}

// The campaign whose text the bad-input tests edit.
std::string SmallCampaign() {
  return std::string(build_paths::SourceDir()) + "/tests/bench/data/small_campaign.json";
}

// Every file under `dir` (relative path -> bytes), the lock file aside.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == ".lock") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    files[fs::relative(entry.path(), dir).string()] = bytes.str();
  }
  return files;
}

// The outputs a finished campaign folder must have, byte for byte.
std::map<std::string, std::string> Outputs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (auto& [name, bytes] : Files(dir)) {
    if (name.rfind("shards/", 0) == 0 || name == "campaign.json") continue;
    out[name] = bytes;
  }
  return out;
}

// The names of the files that differ between two folders' Outputs ("" if none), so that a
// failure does not print the figures' bytes.
std::string Differences(const std::map<std::string, std::string>& a,
                        const std::map<std::string, std::string>& b) {
  std::string names;
  for (const auto& [name, bytes] : a) {
    if (!b.count(name) || b.at(name) != bytes) names += name + " ";
  }
  for (const auto& [name, bytes] : b) {
    if (!a.count(name)) names += name + " ";
  }
  return names;
}

// The complete lines of `file` (0 if it does not exist): a journal's finished rows.
int Lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return static_cast<int>(
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}

// Whether process `pid` has a staging folder (bench/io/temporaries.h) in `dir`: its figure
// script is running.
bool HasStagingFolder(const fs::path& dir, pid_t pid) {
  const std::string prefix = ".eodbench-tmp-" + std::to_string(pid) + "-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0 && entry.is_directory(ec))
      return true;
  }
  return false;
}

// Starts `eodbench sweep` (on 2 threads unless `extra` says otherwise), waits until
// `ready(pid)` holds (polled every millisecond while the sweep runs; at once if there is no
// `ready`), then `delay`, and SIGKILLs it. Returns whether the kill found it still running.
bool KillSweepWhen(const fs::path& out, const std::function<bool(pid_t)>& ready,
                   std::chrono::milliseconds delay = std::chrono::milliseconds(0),
                   const std::string& extra = "") {
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string command = std::string(build_paths::EodbenchBinary()) + " sweep --campaign " +
                                Campaign() + " --out " + out.string() +
                                (extra.find("--jobs") == std::string::npos ? " --jobs 2 " : " ") +
                                extra + " >/dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (ready && !ready(child)) {
    if (::waitpid(child, &status, WNOHANG) == child) return false;  // ended first
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(delay);
  const bool running = ::kill(child, SIGKILL) == 0;
  ::waitpid(child, &status, 0);
  return running && WIFSIGNALED(status);
}

// A `ready` for KillSweepWhen: `file` holds at least `lines` complete lines.
std::function<bool(pid_t)> HasLines(const fs::path& file, int lines) {
  return [file, lines](pid_t) { return Lines(file) >= lines; };
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest -j runs the tests of this fixture at once.
    dir_ = testing::ScratchFolder(std::string("sweep_cli_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    reference_ = dir_ / "reference";
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The one-machine run on one thread into reference_, for the tests that need it.
  void SweepReference() {
    const testing::Outcome r =
        Eodbench("sweep --campaign " + Campaign() + " --out " + reference_.string() + " --jobs 1");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  fs::path dir_, reference_;
};

TEST_F(SweepCli, WritesEveryOutputAndTheSameBytesForAnyJobs) {
  ASSERT_NO_FATAL_FAILURE(SweepReference());
  const auto reference = Outputs(reference_);
  for (const char* name : {"runs.csv", "summary.json", "summary.md"}) {
    EXPECT_TRUE(reference.count(name)) << name;
  }
  EXPECT_FALSE(fs::exists(reference_ / "journal.tsv")) << "the journal outlived the campaign";
  std::istringstream runs(reference.at("runs.csv"));
  std::string line;
  int lines = 0;
  while (std::getline(runs, line)) ++lines;
  EXPECT_EQ(lines, 1 + 5 * 2 * 2);  // header + samples x scenarios x controllers
  const fs::path two = dir_ / "two";
  const testing::Outcome r =
      Eodbench("sweep --campaign " + Campaign() + " --out " + two.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Outputs(two), reference);
  // A complete campaign run again computes nothing and rewrites the same bytes.
  const testing::Outcome again =
      Eodbench("sweep --campaign " + Campaign() + " --out " + two.string() + " --jobs 2");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("20 already done, 0 run now"), std::string::npos) << again.output;
  EXPECT_EQ(Outputs(two), reference);
}

// One folder, one sweep after another, each SIGKILLed at a later moment of the campaign's life
// than the one before, so that every kill but the first interrupts a resumption: before and
// after it claims the folder, after a row (with two runs in flight), between the last row and
// runs.csv, before the summary, and in the figure script. Then a sweep left to finish must end
// byte-identical.
TEST_F(SweepCli, ResumesAfterSigkillAtAnyMomentAndEndsByteIdentical) {
  ASSERT_NO_FATAL_FAILURE(SweepReference());
  const fs::path out = dir_ / "killed";
  const fs::path journal = out / "journal.tsv";
  using std::chrono::milliseconds;
  struct Moment {
    const char* what;
    std::function<bool(pid_t)> ready;
    milliseconds delay;
  };
  const auto figures = [&](pid_t sweep) { return HasStagingFolder(out, sweep); };
  const std::vector<Moment> moments = {
      {"at once", nullptr, milliseconds(0)},
      {"10 ms in", nullptr, milliseconds(10)},
      {"once it has claimed the folder", [&](pid_t) { return fs::exists(out / "campaign.json"); },
       milliseconds(0)},
      {"after 1 row", HasLines(journal, 1), milliseconds(0)},
      {"after 3 rows + 1 ms", HasLines(journal, 3), milliseconds(1)},
      {"after 6 rows + 2 ms", HasLines(journal, 6), milliseconds(2)},
      {"after 10 rows", HasLines(journal, 10), milliseconds(0)},
      {"after 14 rows + 1 ms", HasLines(journal, 14), milliseconds(1)},
      {"after 18 rows", HasLines(journal, 18), milliseconds(0)},
      {"after the last row", HasLines(journal, 20), milliseconds(0)},
      {"once runs.csv is in", [&](pid_t) { return fs::exists(out / "runs.csv"); }, milliseconds(0)},
      {"as the figure script starts", figures, milliseconds(0)},
      {"100 ms into the figure script", figures, milliseconds(100)},
      {"300 ms into the figure script", figures, milliseconds(300)},
  };
  int killed = 0;
  std::string missed;
  for (const Moment& m : moments) {
    if (KillSweepWhen(out, m.ready, m.delay)) {
      ++killed;
    } else {
      missed += std::string(" '") + m.what + "'";
    }
  }
  const testing::Outcome r =
      Eodbench("sweep --campaign " + Campaign() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Outputs(out), Outputs(reference_)) << "after " << moments.size() << " kills";
  // No run was computed twice: the report counts the resumed ones.
  EXPECT_NE(r.output.find(" run now on "), std::string::npos) << r.output;
  EXPECT_GE(killed, static_cast<int>(moments.size()) - 1)
      << "the sweep had ended before the kills" << missed << ": the test did not test";
}

TEST_F(SweepCli, DropsATornJournalLineAndRecomputesOnlyThatRun) {
  ASSERT_NO_FATAL_FAILURE(SweepReference());
  const fs::path out = dir_ / "torn";
  const fs::path journal = out / "journal.tsv";
  ASSERT_TRUE(KillSweepWhen(out, HasLines(journal, 1), std::chrono::milliseconds(0), "--jobs 1"));
  ASSERT_TRUE(fs::exists(journal));
  {
    std::ofstream(journal, std::ios::app) << "deadbeef\t3,1,exp2,pid,1.5";  // a torn write
  }
  const testing::Outcome r =
      Eodbench("sweep --campaign " + Campaign() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Outputs(out), Outputs(reference_));
}

TEST_F(SweepCli, RefusesAFolderOfAnotherCampaignAndTouchesNothing) {
  ASSERT_NO_FATAL_FAILURE(SweepReference());
  const fs::path other = dir_ / "other.json";
  std::ifstream in(Campaign());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("\"seed\": 11"), 10, "\"seed\": 12");
  // The scenarios are relative to the campaign file: keep it beside the original.
  const fs::path beside = fs::path(Campaign()).parent_path() / "sweep_cli_other_campaign.json";
  std::ofstream(beside) << text;
  const auto before = Files(reference_);
  const testing::Outcome r =
      Eodbench("sweep --campaign " + beside.string() + " --out " + reference_.string());
  fs::remove(beside);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("another campaign"), std::string::npos) << r.output;
  EXPECT_EQ(Files(reference_), before);
}

TEST_F(SweepCli, MergedShardsEqualTheOneMachineRun) {
  ASSERT_NO_FATAL_FAILURE(SweepReference());
  const auto reference = Outputs(reference_);
  for (int n : {1, 3, 4}) {
    const fs::path out = dir_ / ("sharded_" + std::to_string(n));
    for (int k = n - 1; k >= 0; --k) {  // any order
      const testing::Outcome r =
          Eodbench("sweep --campaign " + Campaign() + " --out " + out.string() + " --shard " +
                   std::to_string(k) + "/" + std::to_string(n));
      ASSERT_EQ(r.code, 0) << r.output;
    }
    EXPECT_FALSE(fs::exists(out / "runs.csv")) << "a shard wrote the campaign's outputs";
    const testing::Outcome merged = Eodbench("merge --out " + out.string());
    ASSERT_EQ(merged.code, 0) << merged.output;
    EXPECT_EQ(Outputs(out), reference) << n << " shards";
  }
  // The campaign named another way (relative to the current folder, through a detour): its
  // shards merged, and a sweep resumed with yet another spelling, give the same bytes, since
  // summary.json records the campaign by its file name.
  const fs::path campaign = Campaign();
  const std::string relative = "cd " + campaign.parent_path().string() + "/.. && ";
  const std::string spelled = "./data/../data/" + campaign.filename().string();
  const fs::path out = dir_ / "spelled";
  for (const char* shard : {"0/2", "1/2"}) {
    const testing::Outcome r =
        testing::Shell(relative + build_paths::EodbenchBinary() + " sweep --campaign " + spelled +
                       " --out " + out.string() + " --shard " + shard + " 2>&1");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const testing::Outcome merged = Eodbench("merge --out " + out.string());
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_EQ(Differences(Outputs(out), reference), "") << "merged after a relative spelling";
  const testing::Outcome resumed =
      testing::Shell(relative + build_paths::EodbenchBinary() + " sweep --campaign " + "data/" +
                     campaign.filename().string() + " --out " + out.string() + " 2>&1");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(Differences(Outputs(out), reference), "") << "swept again with another spelling";
}

// The shards of one split started together into one DIR (as a Slurm job array does): each
// holds DIR's lock only while claiming it, so none is refused and the merge is the same.
TEST_F(SweepCli, ShardsRunAtOnceIntoOneFolder) {
  ASSERT_NO_FATAL_FAILURE(SweepReference());
  const fs::path out = dir_ / "together";
  const std::string script = "pids=''; for k in 0 1 2 3; do " +
                             std::string(build_paths::EodbenchBinary()) + " sweep --campaign " +
                             Campaign() + " --out " + out.string() +
                             " --shard $k/4 --jobs 1 & pids=\"$pids $!\"; "
                             "done; rc=0; for p in $pids; do wait $p || rc=1; done; exit $rc";
  const int status = std::system(script.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a shard was refused";
  const testing::Outcome merged = Eodbench("merge --out " + out.string());
  ASSERT_EQ(merged.code, 0) << merged.output;
  EXPECT_EQ(Outputs(out), Outputs(reference_));
}

TEST_F(SweepCli, MergeRefusesAMissingPartialOrForeignShardAndWritesNothing) {
  const fs::path out = dir_ / "bad_merge";
  auto sweep = [&](const std::string& shard) {
    return Eodbench("sweep --campaign " + Campaign() + " --out " + out.string() + " --shard " +
                    shard);
  };
  ASSERT_EQ(sweep("0/3").code, 0);
  ASSERT_EQ(sweep("2/3").code, 0);
  testing::Outcome r = Eodbench("merge --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("1-of-3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));

  // One thread: once its first row is in, the shard has 6 more runs to go.
  ASSERT_TRUE(KillSweepWhen(out, HasLines(out / "shards" / "1-of-3" / "journal.tsv", 1),
                            std::chrono::milliseconds(0), "--shard 1/3 --jobs 1"));
  r = Eodbench("merge --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("partial"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));

  ASSERT_EQ(sweep("1/3").code, 0);  // resumes the partial shard
  const fs::path complete = out / "shards" / "2-of-3" / "complete.json";
  std::ifstream in(complete);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const size_t hash = text.find("\"hash\": \"") + 9;
  text[hash] = text[hash] == '0' ? '1' : '0';  // another campaign's shard
  std::ofstream(complete) << text;
  r = Eodbench("merge --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("2-of-3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("another campaign"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
}

// Anything in shards/ that is not the folder of one shard of the split is refused by name,
// before any shard is read: a copy left beside it, or a shard past the split's end.
TEST_F(SweepCli, MergeRefusesAStrayEntryInShards) {
  const fs::path out = dir_ / "stray_shard";
  ASSERT_EQ(
      Eodbench("sweep --campaign " + SmallCampaign() + " --out " + out.string() + " --shard 0/2")
          .code,
      0);
  for (const char* stray : {"0-of-2.bak", "7-of-2", "-1-of-2", "00-of-2"}) {
    fs::create_directory(out / "shards" / stray);
    const testing::Outcome r = Eodbench("merge --out " + out.string());
    EXPECT_EQ(r.code, 2) << stray << ": " << r.output;
    EXPECT_NE(r.output.find((out / "shards" / stray).string() +
                            ": expected only shard folders K-of-N, 0 <= K < N"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out / "runs.csv"));
    fs::remove(out / "shards" / stray);
  }
}

// Bad campaign input: exit 2, one line naming the file and the field, nothing written.
struct BadCampaign {
  std::string name;
  std::string replace;  // a key of the small campaign ...
  std::string with;     // ... and what goes in its place
  std::string expected;
};

void PrintTo(const BadCampaign& c, std::ostream* os) { *os << c.name; }

class BadCampaignTest : public ::testing::TestWithParam<BadCampaign> {};

TEST_P(BadCampaignTest, ExitsTwoNamingTheFieldAndWritesNothing) {
  const BadCampaign& c = GetParam();
  std::ifstream in(SmallCampaign());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(c.replace);
  ASSERT_NE(at, std::string::npos) << c.replace;
  text.replace(at, c.replace.size(), c.with);
  const fs::path file =
      fs::path(SmallCampaign()).parent_path() / ("bad_campaign_" + c.name + ".json");
  std::ofstream(file) << text;
  const fs::path out = testing::ScratchFolder("bad_campaign_" + c.name) / "out";
  const testing::Outcome r =
      Eodbench("sweep --campaign " + file.string() + " --out " + out.string());
  fs::remove(file);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(file.filename().string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "something was written";
  fs::remove_all(out.parent_path());
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, BadCampaignTest,
    ::testing::Values(
        BadCampaign{"UnknownPointer", "\"/payload_mass\"", "\"/payload_mas\"", "vary./payload_mas"},
        BadCampaign{"PointerIntoANumber", "\"/initial_pose/0\"", "\"/duration/0/x\"",
                    "vary./duration/0/x"},
        BadCampaign{"OutOfRangeValue", "\"uniform\": [0, 15]", "\"uniform\": [0, 80]",
                    "vary./payload_mass"},
        BadCampaign{"ReversedBounds", "\"uniform\": [0, 15]", "\"uniform\": [15, 0]",
                    "vary./payload_mass.uniform: expected a <= b"},
        BadCampaign{"UnknownDistribution", "\"uniform\": [0, 15]", "\"gaussian\": [0, 15]",
                    "vary./payload_mass"},
        BadCampaign{"NormalNeedsAClip", "\"normal\": [0.05, 0.03], \"clip\": [0, 0.2]",
                    "\"normal\": [0.05, 0.03]", "vary./sensors/noise_std_deg"},
        BadCampaign{"ZeroSamples", "\"samples\": 5", "\"samples\": 0", "samples"},
        BadCampaign{"NegativeSamples", "\"samples\": 5", "\"samples\": -3", "samples"},
        BadCampaign{"UnknownController", "[\"pid\",", "[\"lqr\",", "unknown controller 'lqr'"},
        BadCampaign{"ParamsForReplay", "[\"pid\",",
                    "[{\"name\": \"replay\", \"label\": \"r\", \"params\": {\"kp\": 1}},",
                    "the replay controller has no parameters"},
        BadCampaign{"BadControllerParameter", "\"observer_bandwidth\": 20",
                    "\"observer_bandwidth\": -20", "observer_bandwidth"},
        BadCampaign{"DuplicateLabel", "\"label\": \"rcsmc-slow\"", "\"label\": \"pid\"",
                    "used twice"},
        BadCampaign{"UnknownKey", "\"seed\": 11", "\"seed\": 11, \"seeds\": 3",
                    "seeds: unknown key"},
        BadCampaign{"MissingScenario", "../../../scenarios/exp3.json",
                    "../../../scenarios/exp9.json", "exp9.json"},
        BadCampaign{"RunTooBigForMemory", "\"/duration\": 3",
                    "\"/duration\": 600, \"/timestep\": 1e-5", "over the memory budget of 4 GiB"},
        BadCampaign{"BadScore", "\"seed\": 11", "\"seed\": 11, \"score\": \"speed\"", "score"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace eodbench
