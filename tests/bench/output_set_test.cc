// bench/io/output_set.h and temporaries.h, in process: what the CLI tests cannot reach.
#include "bench/io/output_set.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "bench/io/input_error.h"
#include "bench/io/temporaries.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("eodbench_output_set_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
  int Entries() const {
    return static_cast<int>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

// The temporary used to be ".<name>.tmp.<pid>.<n>", opened with O_CREAT | O_TRUNC: a symbolic
// link planted at that name was followed, and its target overwritten.
TEST_F(OutputSetTest, SymlinksPlantedAtPredictableTemporaryNamesAreNotFollowed) {
  const fs::path victim = dir_ / "victim.txt";
  Write(victim, "keep me\n");
  for (int n = 0; n < 1000; ++n) {
    fs::create_symlink(
        victim, dir_ / (".out.txt.tmp." + std::to_string(::getpid()) + "." + std::to_string(n)));
  }
  WriteFileAtomically(dir_ / "out.txt", "new\n");
  EXPECT_EQ(Read(victim), "keep me\n");
  EXPECT_EQ(Read(dir_ / "out.txt"), "new\n");
  EXPECT_FALSE(fs::is_symlink(dir_ / "out.txt"));
}

TEST_F(OutputSetTest, TemporariesAreCreatedExclusivelyWithRandomNames) {
  std::string first, second;
  const int a = CreateTemporaryFile(dir_, &first);
  const int b = CreateTemporaryFile(dir_, &second);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  ::close(a);
  ::close(b);
  EXPECT_NE(first, second);
  EXPECT_EQ(TemporaryOwner(fs::path(first).filename().string()), ::getpid());
  struct stat st {};
  ASSERT_EQ(::lstat(first.c_str(), &st), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode));
  EXPECT_EQ(st.st_mode & 0777, 0600u);  // private until Commit gives it its final mode
}

TEST_F(OutputSetTest, OwnerIsReadOnlyFromOurNames) {
  EXPECT_EQ(TemporaryOwner(".eodbench-tmp-123-Ab3dEf"), 123);
  EXPECT_EQ(TemporaryOwner(".eodbench-tmp-123-Ab3dE"), -1);
  EXPECT_EQ(TemporaryOwner(".eodbench-tmp-123-Ab3dEfg"), -1);
  EXPECT_EQ(TemporaryOwner(".eodbench-tmp--Ab3dEf"), -1);
  EXPECT_EQ(TemporaryOwner(".eodbench-tmp-12x-Ab3dEf"), -1);
  EXPECT_EQ(TemporaryOwner(".eodbench-tmp-123-Ab.dEf"), -1);
  EXPECT_EQ(TemporaryOwner("tables.json"), -1);
}

TEST_F(OutputSetTest, NothingIsReplacedUntilCommit) {
  Write(dir_ / "a.txt", "old a\n");
  Write(dir_ / "b.txt", "old b\n");
  {
    OutputSet set;
    const size_t a = set.AddFile(dir_ / "a.txt", "--a");
    const size_t b = set.AddFile(dir_ / "b.txt", "--b");
    set.Put(a, "new a\n");
    set.Put(b, "new b\n");
    EXPECT_EQ(Read(dir_ / "a.txt"), "old a\n");
    EXPECT_EQ(Entries(), 4);  // two temporaries beside the files
  }                           // abandoned: not committed
  EXPECT_EQ(Read(dir_ / "a.txt"), "old a\n");
  EXPECT_EQ(Read(dir_ / "b.txt"), "old b\n");
  EXPECT_EQ(Entries(), 2);
  OutputSet set;
  const size_t a = set.AddFile(dir_ / "a.txt", "--a");
  const size_t b = set.AddFile(dir_ / "b.txt", "--b");
  set.Put(a, "new a\n");
  set.Put(b, "new b\n");
  set.Commit();
  EXPECT_EQ(Read(dir_ / "a.txt"), "new a\n");
  EXPECT_EQ(Read(dir_ / "b.txt"), "new b\n");
  EXPECT_EQ(Entries(), 2);
}

TEST_F(OutputSetTest, AbandonedSetRemovesTheFoldersItCreated) {
  {
    OutputSet set;
    const size_t file = set.AddFile(dir_ / "new" / "deeper" / "x.txt", "--out");
    set.Put(file, "x");
    EXPECT_TRUE(fs::exists(dir_ / "new" / "deeper"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "new"));
}

TEST_F(OutputSetTest, StagedFilesAreMovedIntoPlaceOnCommit) {
  Write(dir_ / "x.csv", "old\n");
  ASSERT_EQ(::chmod((dir_ / "x.csv").c_str(), 0604), 0);
  OutputSet set;
  set.AddFile(dir_ / "x.csv", "--traces");
  set.AddFile(dir_ / "y.csv", "--traces");
  const fs::path staging = set.StagingFolder(dir_);
  EXPECT_EQ(TemporaryOwner(staging.filename().string()), ::getpid());
  WriteFileAtomically(staging / "x.csv", "new x\n");
  WriteFileAtomically(staging / "y.csv", "new y\n");
  EXPECT_EQ(Read(dir_ / "x.csv"), "old\n");
  set.Commit();
  EXPECT_EQ(Read(dir_ / "x.csv"), "new x\n");
  EXPECT_EQ(Read(dir_ / "y.csv"), "new y\n");
  EXPECT_FALSE(fs::exists(staging));
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "x.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0604u);
}

// A staged name that is a FIFO at the destination is written into it, never replaced.
TEST_F(OutputSetTest, StagedOutputThatIsAFifoIsWrittenDirectly) {
  const fs::path fifo = dir_ / "x.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(fifo, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    got = text.str();
  });
  OutputSet set;
  set.AddFile(fifo, "--traces");
  WriteFileAtomically(set.StagingFolder(dir_) / "x.csv", "staged\n");
  set.Commit();
  reader.join();
  EXPECT_EQ(got, "staged\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(Entries(), 1);
}

TEST_F(OutputSetTest, NewFilesGetTheUmasksMode) {
  const mode_t mask = ::umask(022);
  ::umask(mask);
  WriteFileAtomically(dir_ / "new.txt", "x");
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "new.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666u & ~mask);
}

TEST_F(OutputSetTest, InputsCannotBeOutputs) {
  Write(dir_ / "in.json", "{}");
  OutputSet set;
  set.AddInput(dir_ / "in.json");
  EXPECT_THROW(set.AddFile(dir_ / "in.json", "--out"), InputError);
  EXPECT_THROW(set.AddFile(dir_ / "." / "in.json", "--out"), InputError);
}

}  // namespace
}  // namespace eodbench
