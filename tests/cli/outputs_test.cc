// What eodbench writes, and where: special files written but never replaced, modes kept, sets
// of files replaced together under a lock, orphans of killed runs removed, stdout checked.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::Outcome;

const std::string kPaper = std::string(build_paths::SourceDir()) + "/reports/paper.json";
const std::string kTables = std::string(build_paths::SourceDir()) + "/reports/tables.json";

class Outputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchFolder(std::string("outputs_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    scenario_ = testing::WriteText(dir_ / "short.json", testing::ScenarioWith(""));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Run(const std::string& extra) const {
    return "run --controller pid --scenario " + scenario_.string() + " " + extra;
  }
  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static size_t Lines(const std::string& text) {
    return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  }

  fs::path dir_;
  fs::path scenario_;
};

// A process that has exited and been reaped: its pid names no live process.
pid_t DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

// --trace /dev/null as root used to rename a regular file over /dev/null. The test uses a
// character device of its own (the same device numbers as /dev/null), never the real one.
TEST_F(Outputs, CharacterDeviceIsWrittenNotReplaced) {
  const fs::path device = dir_ / "null";
  if (::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    GTEST_SKIP() << "cannot make a device node here (needs CAP_MKNOD)";
  }
  const Outcome r = Eodbench(Run("--trace " + device.string()));
  EXPECT_EQ(r.code, 0) << r.output;
  struct stat st {};
  ASSERT_EQ(::lstat(device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device was replaced by a regular file";
}

TEST_F(Outputs, FifoIsWrittenNotReplaced) {
  const fs::path fifo = dir_ / "trace.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // A reader that gives up after 60 s, so a broken writer cannot hang the test for ever.
  const fs::path got = dir_ / "got.csv";
  const std::string reader = "timeout 60 cat " + fifo.string() + " > " + got.string() + " &";
  ASSERT_EQ(std::system(reader.c_str()), 0);
  const Outcome r = Eodbench(Run("--trace " + fifo.string()));
  EXPECT_EQ(r.code, 0) << r.output;
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by a regular file";
  for (int i = 0; i < 100 && Lines(Read(got)) < 1002; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(Lines(Read(got)), 1002u) << "header + 1 s at 1 ms, both ends";
}

// /dev/fd/1 (like /dev/stdout) is this process's stdout: the trace goes there, the summary to
// stderr. (The test avoids /dev/stdout itself: before the fix, root replaced that symlink.)
TEST_F(Outputs, TraceToStdoutGoesToStdout) {
  const fs::path err = dir_ / "stderr.txt";
  const Outcome r = Eodbench(Run("--trace /dev/fd/1 2>" + err.string()));
  EXPECT_EQ(r.code, 0) << r.output << Read(err);
  EXPECT_EQ(r.output.rfind("t,qd1,qd2,qd3,q1,q2,q3", 0), 0u) << r.output.substr(0, 200);
  EXPECT_EQ(Lines(r.output), 1002u);
  EXPECT_NE(Read(err).find("short-pid: ok"), std::string::npos) << Read(err);
}

TEST_F(Outputs, ReplacedFileKeepsItsMode) {
  const fs::path trace = testing::WriteText(dir_ / "trace.csv", "old\n");
  ASSERT_EQ(::chmod(trace.c_str(), 0640), 0);
  const Outcome r = Eodbench(Run("--trace " + trace.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  struct stat st {};
  ASSERT_EQ(::stat(trace.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(Read(trace).rfind("t,qd1", 0), 0u);
}

TEST_F(Outputs, SymbolicLinkAtTheOutputIsReplacedNotFollowed) {
  const fs::path victim = testing::WriteText(dir_ / "victim.txt", "keep me\n");
  const fs::path link = dir_ / "trace.csv";
  fs::create_symlink(victim, link);
  const Outcome r = Eodbench(Run("--trace " + link.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Read(victim), "keep me\n");
  EXPECT_FALSE(fs::is_symlink(link));
  EXPECT_EQ(Read(link).rfind("t,qd1", 0), 0u);
}

TEST_F(Outputs, MetricsFailsWhenStdoutIsFull) {
  const fs::path trace = dir_ / "t.csv";
  ASSERT_EQ(Eodbench(Run("--trace " + trace.string())).code, 0);
  const Outcome full = Eodbench("metrics --trace " + trace.string() + " > /dev/full");
  EXPECT_EQ(full.code, 2) << full.output;
  EXPECT_NE(full.output.find("stdout: cannot write"), std::string::npos) << full.output;
  const Outcome closed = Eodbench("metrics --trace " + trace.string() + " >&-");
  EXPECT_EQ(closed.code, 2) << closed.output;
  EXPECT_NE(closed.output.find("stdout: cannot write: it is closed"), std::string::npos)
      << closed.output;
}

TEST_F(Outputs, TuneFailsWhenStdoutIsFull) {
  const Outcome r = Eodbench("tune --controller pid --budget 2 --scenario " + scenario_.string() +
                             " > /dev/full");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("stdout: cannot write"), std::string::npos) << r.output;
}

// The output folder is checked before the simulation; the trace used to be written first.
TEST_F(Outputs, BadOutFolderIsRefusedBeforeTheTraceIsWritten) {
  const fs::path file = testing::WriteText(dir_ / "not-a-folder", "");
  const fs::path trace = dir_ / "t.csv";
  const Outcome r = Eodbench(Run("--trace " + trace.string() + " --out " + file.string()));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(trace));
}

// A killed run's temporaries (its pid is gone) are removed by the next run into the folder;
// a live process's, and names that are not ours, are left alone.
TEST_F(Outputs, OrphanTemporariesOfDeadRunsAreRemoved) {
  const std::string dead = std::to_string(DeadPid());
  const std::string alive = std::to_string(::getpid());
  const fs::path out = dir_ / "out";
  fs::create_directories(out / (".eodbench-tmp-" + dead + "-Ab3dEf"));  // a staging folder
  testing::WriteText(out / (".eodbench-tmp-" + dead + "-Ab3dEf") / "x-pid.csv", "half");
  testing::WriteText(out / (".eodbench-tmp-" + dead + "-q9W2zz"), "half");
  testing::WriteText(out / (".eodbench-tmp-" + alive + "-q9W2zz"), "in use");
  testing::WriteText(out / (".eodbench-tmp-" + dead + "-toolong1"), "not ours");
  testing::WriteText(out / (".thresholds.json.tmp." + dead + ".0"), "not ours");
  const Outcome r =
      Eodbench("thresholds --results " + kTables + " --out " + (out / "th.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / (".eodbench-tmp-" + dead + "-Ab3dEf")));
  EXPECT_FALSE(fs::exists(out / (".eodbench-tmp-" + dead + "-q9W2zz")));
  EXPECT_TRUE(fs::exists(out / (".eodbench-tmp-" + alive + "-q9W2zz")));
  EXPECT_TRUE(fs::exists(out / (".eodbench-tmp-" + dead + "-toolong1")));
  EXPECT_TRUE(fs::exists(out / (".thresholds.json.tmp." + dead + ".0")));
  EXPECT_TRUE(fs::exists(out / "th.json"));
}

// A second writer into a folder another eodbench is committing into waits for it, and says so.
// The test holds the lock itself, as the first writer would.
TEST_F(Outputs, SecondWriterWaitsForTheFolderLock) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  const int lock = ::open(out.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(lock, 0);
  ASSERT_EQ(::flock(lock, LOCK_EX), 0);
  const fs::path log = dir_ / "log.txt";
  const std::string command = "timeout -k 5 120 " + std::string(build_paths::EodbenchBinary()) +
                              " tables --controllers pid --paper " + kPaper + " --scenarios " +
                              scenario_.string() + " --out " + out.string() + " > " + log.string() +
                              " 2>&1 < /dev/null";
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(lock);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  bool waiting = false;
  for (int i = 0; i < 600 && !waiting; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    waiting = Read(log).find("waiting for another eodbench") != std::string::npos;
    if (fs::exists(out / "tables.json")) break;
  }
  EXPECT_TRUE(waiting) << Read(log);
  EXPECT_FALSE(fs::exists(out / "tables.json")) << "written while another writer held the folder";
  ::flock(lock, LOCK_UN);
  ::close(lock);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << Read(log);
  EXPECT_TRUE(fs::exists(out / "tables.json") && fs::exists(out / "tables.md") &&
              fs::exists(out / "timing.json"));
}

// Two writers racing into one --out leave one whole set: tables.json, tables.md and
// timing.json of the same run.
TEST_F(Outputs, ConcurrentWritersLeaveOneWholeSet) {
  const fs::path out = dir_ / "out";
  auto command = [&](const std::string& controller) {
    return "timeout -k 5 120 " + std::string(build_paths::EodbenchBinary()) +
           " tables --controllers " + controller + " --paper " + kPaper + " --scenarios " +
           scenario_.string() + " --out " + out.string() + " > /dev/null 2>&1 < /dev/null";
  };
  for (int round = 0; round < 3; ++round) {
    const std::string both = "(" + command("pid") + ") & (" + command("abftsmc") + ") & wait";
    ASSERT_EQ(std::system(both.c_str()), 0);
    const nlohmann::json tables = nlohmann::json::parse(Read(out / "tables.json"));
    const nlohmann::json timing = nlohmann::json::parse(Read(out / "timing.json"));
    const std::string controller = tables["controllers"][0];
    const std::string other = controller == "pid" ? "abftsmc" : "pid";
    EXPECT_TRUE(timing["runs"]["short"].contains(controller)) << timing.dump();
    EXPECT_FALSE(timing["runs"]["short"].contains(other));
    const std::string markdown = Read(out / "tables.md");
    EXPECT_NE(markdown.find("| " + controller + " | "), std::string::npos);
    EXPECT_EQ(markdown.find("| " + other + " | "), std::string::npos);
  }
}

// Ctrl-C while `tables` runs: no output replaced, no temporary or staging folder left.
TEST_F(Outputs, CtrlCDuringTablesLeavesNoStagingBehind) {
  const fs::path longer =
      testing::WriteText(dir_ / "longer.json", testing::ScenarioWith("\"duration\": 60"));
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "traces");
  const std::string command = "timeout -s INT 1.5 " + std::string(build_paths::EodbenchBinary()) +
                              " tables --jobs 2 --controllers pid abftsmc --paper " + kPaper +
                              " --scenarios " + longer.string() + " --out " + out.string() +
                              " --traces " + (out / "traces").string() + " > /dev/null 2>&1";
  std::system(command.c_str());
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().rfind(".eodbench-tmp-", 0), std::string::npos)
        << "left behind: " << entry.path();
  }
  const bool all = fs::exists(out / "tables.json") && fs::exists(out / "tables.md") &&
                   fs::exists(out / "timing.json") && fs::exists(out / "traces/longer-pid.csv") &&
                   fs::exists(out / "traces/longer-abftsmc.csv");
  const bool none = !fs::exists(out / "tables.json") && fs::is_empty(out / "traces");
  EXPECT_TRUE(all || none) << "a partial set";
}

}  // namespace
}  // namespace eodbench
