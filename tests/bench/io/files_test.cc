// bench/io/files.h: which paths an input may be (checked without opening them), reading one
// whole, telling two names of one file apart, writing one file atomically, and the standard
// descriptors.
#include "bench/io/files.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "bench/io/input_error.h"
#include "tests/bench/scratch_folder.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::MessageOf;

class FilesTest : public testing::ScratchFolder {
 protected:
  std::string CheckError(const fs::path& path, std::uintmax_t max_bytes = kMaxInputBytes,
                         std::string_view what = "file") {
    return MessageOf<InputError>([&] { CheckInputFile(path, max_bytes, what); });
  }
  std::string ReadError(const fs::path& path, std::uintmax_t max_bytes = kMaxInputBytes) {
    return MessageOf<InputError>([&] { ReadTextFile(path, max_bytes); });
  }
  int Entries() const {
    const fs::directory_iterator begin(folder());
    return static_cast<int>(std::distance(begin, fs::directory_iterator()));
  }
};

TEST_F(FilesTest, ReadsAFileByteForByte) {
  const std::string bytes("a\r\nb\0c\xff\n", 8);
  const fs::path path = Write("in.txt", bytes);
  EXPECT_NO_THROW(CheckInputFile(path));
  EXPECT_EQ(ReadTextFile(path), bytes);
  fs::create_symlink(path, folder() / "link");
  EXPECT_EQ(ReadTextFile(folder() / "link"), bytes);
}

TEST_F(FilesTest, AMissingFileIsNamedWithWhatItWasMeantToBe) {
  const fs::path missing = folder() / "missing.json";
  EXPECT_EQ(CheckError(missing), missing.string() + ": no such file");
  EXPECT_EQ(CheckError(missing, kMaxInputBytes, "scenario"),
            missing.string() + ": no such scenario");
  EXPECT_EQ(ReadError(missing), missing.string() + ": no such file");
  const fs::path under_a_file = Write("plain", "x") / "inner.json";
  EXPECT_EQ(CheckError(under_a_file),
            under_a_file.string() + ": no such file (a folder on its path is a file)");
}

TEST_F(FilesTest, AnEmptyAnOverlongOrALoopingNameIsRefused) {
  EXPECT_EQ(CheckError(""), "<input>: expected a file name, got an empty one");
  const fs::path overlong = folder() / std::string(300, 'n');
  EXPECT_EQ(CheckError(overlong), overlong.string() + ": the name is too long");
  fs::create_symlink(folder() / "b", folder() / "a");
  fs::create_symlink(folder() / "a", folder() / "b");
  EXPECT_EQ(CheckError(folder() / "a"),
            (folder() / "a").string() + ": too many levels of symbolic links");
}

TEST_F(FilesTest, AFolderIsRefused) {
  EXPECT_EQ(CheckError(folder()), folder().string() + ": expected a file, found a folder");
  EXPECT_EQ(ReadError(folder()), folder().string() + ": expected a file, found a folder");
}

// Opening a FIFO for reading would block until a writer came: it is refused unopened.
TEST_F(FilesTest, AFifoIsRefusedWithoutOpeningIt) {
  const fs::path fifo = folder() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string expected =
      fifo.string() +
      ": expected a regular file, found a FIFO (named pipe) (inputs are read from "
      "regular files only)";
  EXPECT_EQ(CheckError(fifo), expected);
  EXPECT_EQ(ReadError(fifo), expected);
}

TEST_F(FilesTest, ADeviceAndASocketAreRefused) {
  EXPECT_EQ(CheckError("/dev/null"),
            "/dev/null: expected a regular file, found a character device "
            "(inputs are read from regular files only)");
  const fs::path socket_path = folder() / "socket";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(socket_path.string().size(), sizeof address.sun_path);
  socket_path.string().copy(address.sun_path, sizeof address.sun_path - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(CheckError(socket_path), socket_path.string() +
                                         ": expected a regular file, found a "
                                         "socket (inputs are read from regular "
                                         "files only)");
  ::close(fd);
}

TEST_F(FilesTest, TheSizeCapIsInclusiveAndAnEmptyFileIsRefused) {
  const fs::path path = Write("ten.txt", "0123456789");
  EXPECT_EQ(ReadTextFile(path, 10), "0123456789");
  EXPECT_EQ(CheckError(path, 9), path.string() +
                                     ": expected a file of at most 9 B (the input "
                                     "size cap), this one is 10 B");
  EXPECT_EQ(ReadError(path, 9), CheckError(path, 9));
  const fs::path empty = Write("empty.txt", "");
  EXPECT_NO_THROW(CheckInputFile(empty));
  EXPECT_EQ(ReadError(empty), empty.string() + ": the file is empty");
}

// The default cap, on a sparse file: refused from its size, before a byte is read.
TEST_F(FilesTest, AFileAboveTheInputCapIsRefusedUnread) {
  const fs::path big = Write("big.json", "");
  fs::resize_file(big, kMaxInputBytes + 1);
  EXPECT_EQ(ReadError(big), big.string() +
                                ": expected a file of at most 64 MiB (the input size "
                                "cap), this one is 64 MiB");
}

TEST_F(FilesTest, IdentifyFileSeesOneFileThroughEveryName) {
  const fs::path a = Write("a", "x");
  const fs::path b = Write("b", "x");
  fs::create_hard_link(a, folder() / "hard");
  fs::create_symlink(a, folder() / "soft");
  ASSERT_TRUE(IdentifyFile(a).has_value());
  EXPECT_EQ(IdentifyFile(folder() / "hard"), IdentifyFile(a));
  EXPECT_EQ(IdentifyFile(folder() / "soft"), IdentifyFile(a));
  EXPECT_EQ(IdentifyFile(folder() / "." / "a"), IdentifyFile(a));
  EXPECT_NE(IdentifyFile(b), IdentifyFile(a));
  EXPECT_EQ(IdentifyFile(folder() / "missing"), std::nullopt);
  EXPECT_EQ(IdentifyFile(""), std::nullopt);
}

TEST(DescribeFileType, NamesEveryKind) {
  EXPECT_EQ(DescribeFileType(S_IFREG | 0644), "a regular file");
  EXPECT_EQ(DescribeFileType(S_IFDIR | 0755), "a folder");
  EXPECT_EQ(DescribeFileType(S_IFIFO), "a FIFO (named pipe)");
  EXPECT_EQ(DescribeFileType(S_IFCHR), "a character device");
  EXPECT_EQ(DescribeFileType(S_IFBLK), "a block device");
  EXPECT_EQ(DescribeFileType(S_IFSOCK), "a socket");
  EXPECT_EQ(DescribeFileType(S_IFLNK), "a symbolic link");
  EXPECT_EQ(DescribeFileType(0), "a special file");
}

TEST_F(FilesTest, WriteFileAtomicallyReplacesAFileAndLeavesNothingElse) {
  const fs::path path = Write("out.json", "old\n");
  ::chmod(path.c_str(), 0640);
  WriteFileAtomically(path, "new\n");
  EXPECT_EQ(Read(path), "new\n");
  EXPECT_EQ(fs::status(path).permissions(), fs::perms(0640));
  EXPECT_EQ(Entries(), 1);
  WriteFileAtomically(folder() / "sub" / "new.json", "x");
  EXPECT_EQ(Read(folder() / "sub" / "new.json"), "x");
}

TEST_F(FilesTest, WriteFileAtomicallyRefusesAnUnusablePathNamingTheFlag) {
  EXPECT_EQ(MessageOf<InputError>([&] { WriteFileAtomically(folder(), "x", "--table"); }),
            folder().string() + ": --table: expected a file to write, found a folder");
  const fs::path plain = Write("plain", "keep");
  EXPECT_EQ(MessageOf<InputError>([&] { WriteFileAtomically(plain / "out.json", "x", "--table"); }),
            plain.string() + ": --table: expected a folder, found a regular file");
  EXPECT_EQ(Read(plain), "keep");
  EXPECT_EQ(Entries(), 1);
}

// A write that fails half-way (here: past the file size limit) replaces nothing and leaves no
// temporary behind.
TEST_F(FilesTest, AFailedWriteLeavesTheOldFileWhole) {
  const fs::path path = Write("out.csv", "old contents\n");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = MessageOf<OutputError>(
      [&] { WriteFileAtomically(path, std::string(100000, 'x'), "--trace"); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message, path.string() + ": --trace: cannot write: File too large");
  EXPECT_EQ(Read(path), "old contents\n");
  EXPECT_EQ(Entries(), 1);
}

// The standard-descriptor tests run in a child (a death test), whose descriptors they change.
// Writes to std::cout and flushes: exit code 7 and FlushStdout()'s message on stderr if it
// throws OutputError, else 0.
[[noreturn]] void WriteToStdoutAndExit() {
  std::cout << "lost";
  try {
    FlushStdout();
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::_Exit(7);
  }
  std::_Exit(0);
}

TEST(FlushStdout, ReportsOutputLostOnAFullDevice) {
  EXPECT_EXIT(
      {
        const int full = ::open("/dev/full", O_WRONLY);
        ::dup2(full, STDOUT_FILENO);
        WriteToStdoutAndExit();
      },
      ::testing::ExitedWithCode(7), "stdout: cannot write: No space left on device");
}

TEST(ReserveStandardDescriptors, AClosedStdoutBecomesDevNullAndWritingToItFails) {
  EXPECT_EXIT(
      {
        ::close(STDOUT_FILENO);
        ReserveStandardDescriptors();
        if (::fcntl(STDOUT_FILENO, F_GETFD) == -1) std::_Exit(1);  // fd 1 exists again
        const int next = ::open("/dev/null", O_RDONLY);
        if (next <= STDERR_FILENO) std::_Exit(2);  // nothing opened later takes fd 1
        WriteToStdoutAndExit();
      },
      ::testing::ExitedWithCode(7), "stdout: cannot write: it is closed");
}

}  // namespace
}  // namespace eodbench
