// bench/campaign/journal.h: the journal a sweep appends finished rows to, read back after a
// kill (a torn or corrupt line ends the valid prefix), runs.csv read back likewise, and the
// index of where each run's row is.
#include "bench/campaign/journal.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench/campaign/campaign.h"
#include "bench/campaign/run_row.h"
#include "bench/io/input_error.h"
#include "tests/bench/scratch_folder.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::MessageOf;

class JournalTest : public testing::ScratchFolder {
 protected:
  // One scenario, two controllers: run = sample * 2 + controller.
  JournalTest() {
    campaign_.file = "c.json";
    campaign_.scenarios.push_back({"exp1", "exp1.json", {}});
    campaign_.controllers.push_back({"pid", "pid", {}});
    campaign_.controllers.push_back({"rcsmc", "rcsmc", {}});
    campaign_.samples = 100;
  }

  // The runs.csv line of `run` (status ok, no metrics); `reason` tells two rows of one run apart.
  std::string Row(long long run, const std::string& reason = "") const {
    RunRow row;
    row.run = run;
    row.sample = run / 2;
    row.controller = static_cast<size_t>(run % 2);
    row.reason = reason;
    return FormatRunRow(campaign_, row);
  }
  fs::path JournalPath() const { return folder() / "journal"; }
  // Appends each row to the journal, which is created if need be.
  void Append(const std::vector<std::string>& rows) const {
    std::error_code ec;
    const auto size = fs::file_size(JournalPath(), ec);
    Journal journal(JournalPath(), ec ? 0 : static_cast<off_t>(size));
    for (const std::string& row : rows) journal.Append(row);
  }
  void AppendRaw(const std::string& bytes) const {
    std::ofstream(JournalPath(), std::ios::binary | std::ios::app) << bytes;
  }
  off_t JournalSize() const { return static_cast<off_t>(fs::file_size(JournalPath())); }

  Campaign campaign_;
  RowIndex index_{200};
};

TEST_F(JournalTest, AppendedRowsAreReadBackByRun) {
  Append({Row(0), Row(3), Row(5)});
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index_), JournalSize());
  EXPECT_EQ(index_.Count(), 3);
  EXPECT_TRUE(index_.Has(3));
  EXPECT_FALSE(index_.Has(1));
  EXPECT_EQ(index_.Text(0), Row(0));
  EXPECT_EQ(index_.Text(3), Row(3));
  EXPECT_EQ(index_.Text(5), Row(5));
}

TEST_F(JournalTest, EachLineIsACrc32InHexATabAndTheRow) {
  Append({Row(0), Row(1)});
  std::ifstream in(JournalPath(), std::ios::binary);
  std::string line;
  for (long long run : {0, 1}) {
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_TRUE(std::regex_match(line, std::regex("[0-9a-f]{8}\t.*"))) << line;
    EXPECT_EQ(line.substr(9), Row(run));
  }
  EXPECT_FALSE(std::getline(in, line));
}

// A kill in the middle of a write leaves a last line without its line break: it is not read,
// the journal is cut back to the valid prefix on reopening, and appending goes on from there.
TEST_F(JournalTest, ATornLastLineIsCutAndAppendingContinues) {
  Append({Row(0), Row(1)});
  const off_t whole = JournalSize();
  AppendRaw("0123abcd\t" + Row(2).substr(0, 10));
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index_), whole);
  EXPECT_EQ(index_.Count(), 2);
  {
    Journal journal(JournalPath(), whole);
    EXPECT_EQ(JournalSize(), whole);
    journal.Append(Row(2));
  }
  RowIndex again(200);
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, again), JournalSize());
  EXPECT_EQ(again.Count(), 3);
  EXPECT_EQ(again.Text(2), Row(2));
}

TEST_F(JournalTest, ALineWhoseCrcDoesNotMatchEndsTheValidPrefix) {
  Append({Row(0), Row(1), Row(2)});
  std::string bytes = Read(JournalPath());
  const size_t second = bytes.find('\n') + 1;
  bytes[second + 9] = bytes[second + 9] == '1' ? '2' : '1';  // the second row's first digit
  std::ofstream(JournalPath(), std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index_), static_cast<off_t>(second));
  EXPECT_EQ(index_.Count(), 1);
  EXPECT_FALSE(index_.Has(2)) << "nothing after the corrupt line is trusted";
}

TEST_F(JournalTest, ALineWithoutATabEndsTheValidPrefix) {
  Append({Row(0)});
  const off_t one = JournalSize();
  AppendRaw("no tab here\n");
  Append({Row(1)});
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index_), one);
  EXPECT_EQ(index_.Count(), 1);
}

// A line with a right CRC whose row is not one of this campaign's: another width, or a run
// whose sample is past the campaign's samples.
TEST_F(JournalTest, ARowThatIsNotThisCampaignsEndsTheValidPrefix) {
  const off_t one = static_cast<off_t>(9 + Row(0).size() + 1);
  for (const std::string& bad : {std::string("a,b,c"), Row(200)}) {
    fs::remove(JournalPath());
    Append({Row(0), bad, Row(1)});
    RowIndex index(200);
    EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index), one) << bad;
    EXPECT_EQ(index.Count(), 1) << bad;
  }
}

TEST_F(JournalTest, TheFirstRowOfARunIsKept) {
  Append({Row(1, "first"), Row(1, "second")});
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index_), JournalSize());
  EXPECT_EQ(index_.Count(), 1);
  EXPECT_EQ(index_.Text(1), Row(1, "first"));
}

TEST_F(JournalTest, AMissingJournalHasNoRowsAndIsCreatedEmpty) {
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index_), 0);
  EXPECT_EQ(index_.Count(), 0);
  Journal journal(JournalPath(), 0);
  EXPECT_TRUE(fs::is_regular_file(JournalPath()));
  EXPECT_EQ(JournalSize(), 0);
}

TEST_F(JournalTest, AJournalThatCannotBeOpenedIsNamed) {
  const auto opens = [](const fs::path& path) {
    return MessageOf<std::runtime_error>([&] { Journal(path, 0); });
  };
  EXPECT_EQ(opens(folder()), folder().string() +
                                 ": expected a regular file for the campaign's journal, found a "
                                 "folder; remove it");
  EXPECT_EQ(opens(folder() / "no" / "journal"),
            (folder() / "no" / "journal").string() +
                ": cannot open the journal: No such file or directory");
  // A symbolic link planted at the journal's name is not followed.
  const fs::path target = Write("target", "keep\n");
  fs::create_symlink(target, JournalPath());
  const std::string link = JournalPath().string() +
                           ": expected a regular file for the campaign's journal, found a "
                           "symbolic link; remove it";
  EXPECT_EQ(opens(JournalPath()), link);
  EXPECT_EQ(MessageOf<InputError>([&] { ScanJournal(JournalPath(), campaign_, index_); }), link);
  EXPECT_EQ(Read(target), "keep\n");
}

// A FIFO at the journal's name, with no writer and with a reader: neither scanning nor
// appending waits on it (an open() without O_NONBLOCK would block forever); both refuse it.
TEST_F(JournalTest, AFifoAtTheJournalIsRefusedWithoutBlocking) {
  ASSERT_EQ(::mkfifo(JournalPath().c_str(), 0644), 0);
  const std::string fifo = "expected a regular file, found a FIFO (named pipe)";
  const std::string scan =
      MessageOf<InputError>([&] { ScanJournal(JournalPath(), campaign_, index_); });
  EXPECT_NE(scan.find(JournalPath().string() + ": " + fifo), std::string::npos) << scan;
  const std::string journal = JournalPath().string() +
                              ": expected a regular file for the campaign's journal, found a "
                              "FIFO (named pipe); remove it";
  EXPECT_EQ(MessageOf<InputError>([&] { Journal(JournalPath(), 0); }), journal);
  // With a reader holding it open, an O_NONBLOCK open for writing succeeds: fstat refuses it.
  const int reader = ::open(JournalPath().c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  EXPECT_EQ(MessageOf<InputError>([&] { Journal(JournalPath(), 0); }), journal);
  ::close(reader);
  EXPECT_NE(MessageOf<InputError>([&] { index_.Open(JournalPath()); }).find(fifo),
            std::string::npos);
}

// One write(2) per row under a mutex: rows appended from several threads stay whole lines.
TEST_F(JournalTest, RowsAppendedFromSeveralThreadsStayWhole) {
  {
    Journal journal(JournalPath(), 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&, t] {
        for (long long run = t; run < 200; run += 4) journal.Append(Row(run));
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  EXPECT_EQ(ScanJournal(JournalPath(), campaign_, index_), JournalSize());
  EXPECT_EQ(index_.Count(), 200);
  EXPECT_EQ(index_.Text(199), Row(199));
}

TEST_F(JournalTest, RowIndexNamesWhatItCannotReadBack) {
  const fs::path missing = folder() / "missing";
  EXPECT_EQ(MessageOf<std::runtime_error>([&] { index_.Open(missing); }),
            missing.string() + ": no such file");
  EXPECT_EQ(MessageOf<std::runtime_error>([&] { index_.Text(7); }),
            "run 7 has no finished row to read back");
  Append({Row(0), Row(1)});
  ScanJournal(JournalPath(), campaign_, index_);
  fs::resize_file(JournalPath(), 10);  // cut under the index
  const std::string cut = MessageOf<std::runtime_error>([&] { index_.Text(1); });
  EXPECT_TRUE(cut.starts_with("cannot read a finished run back: ")) << cut;
}

TEST_F(JournalTest, RunsCsvRowsAfterItsHeaderAreReadUpToTheFirstInvalidOne) {
  const std::string header = RunRowHeader(campaign_) + "\n";
  const std::string rows = Row(0) + "\n" + Row(1) + "\nnot a row\n" + Row(2) + "\n";
  const fs::path csv = Write("runs.csv", header + rows);
  ScanRunsCsv(csv, campaign_, index_);
  EXPECT_EQ(index_.Count(), 2);
  EXPECT_EQ(index_.Text(1), Row(1));
  // A last line without its line break is not trusted.
  RowIndex torn(200);
  ScanRunsCsv(Write("torn.csv", header + Row(0) + "\n" + Row(1)), campaign_, torn);
  EXPECT_EQ(torn.Count(), 1);
}

TEST_F(JournalTest, RunsCsvOfAnotherCampaignMissingOrAFolderGivesNoRows) {
  ScanRunsCsv(Write("other.csv", "run,sample\n" + Row(0) + "\n"), campaign_, index_);
  ScanRunsCsv(folder() / "missing.csv", campaign_, index_);
  ScanRunsCsv(folder(), campaign_, index_);
  EXPECT_EQ(index_.Count(), 0);
}

TEST_F(JournalTest, ARowAlreadyIndexedIsNotReplacedByALaterFile) {
  Append({Row(0, "journal")});
  ScanJournal(JournalPath(), campaign_, index_);
  const std::string rows = Row(0, "csv") + "\n" + Row(1, "csv") + "\n";
  ScanRunsCsv(Write("runs.csv", RunRowHeader(campaign_) + "\n" + rows), campaign_, index_);
  EXPECT_EQ(index_.Text(0), Row(0, "journal"));
  EXPECT_EQ(index_.Text(1), Row(1, "csv"));
}

// A full disk on an append is OutputError naming the journal (exit 2), not an internal error:
// on a small tmpfs filled to the last byte.
TEST_F(JournalTest, AnAppendToAFullDiskIsAnOutputErrorNamingTheJournal) {
  const fs::path disk = folder() / "disk";
  fs::create_directories(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=16k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  }
  const fs::path path = disk / "journal.tsv";
  std::string message;
  {
    Journal journal(path, 0);
    {
      const int fd = ::open((disk / "filler").c_str(), O_WRONLY | O_CREAT, 0644);
      const std::string block(4096, 'x');
      while (::write(fd, block.data(), block.size()) > 0) {
      }
      ::close(fd);
    }
    try {
      for (int k = 0; k < 64; ++k) journal.Append(Row(k, "full"));
    } catch (const OutputError& e) {
      message = e.what();
    }
  }
  ::umount2(disk.c_str(), MNT_DETACH);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
}

}  // namespace
}  // namespace eodbench
