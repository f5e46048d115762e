#ifndef EODBENCH_BENCH_IO_FILES_H_
#define EODBENCH_BENCH_IO_FILES_H_

// Reading the files a user gives, and the process-wide set-up that writing them needs.
// Writing several outputs as one set is bench/io/output_set.h.

#include <sys/types.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace eodbench {

// The largest input file eodbench reads: scenarios, --params, voltage CSVs, thresholds,
// tables.json, paper.json, the model and every file it names. A larger one is refused before
// it is read, so a wrong path (a disk image, a log) cannot exhaust memory.
// The text of errno now, for messages ("cannot open: No such file or directory").
inline std::string Errno() { return std::strerror(errno); }

inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{64} << 20;  // 64 MiB
// Traces (`metrics --trace`) may be larger: a 600 s run at 1 ms is about 200 MB of CSV.
inline constexpr std::uintmax_t kMaxTraceBytes = std::uintmax_t{512} << 20;  // 512 MiB

// Checks, without opening it, that `path` is a readable regular file of at most `max_bytes`.
// Everything else is an InputError naming the path: missing ("no such <what>"), a folder, a
// FIFO, a device, a socket, unreadable, or too large. Opening a FIFO blocks until someone
// writes to it, which is why this never opens anything.
void CheckInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes = kMaxInputBytes,
                    std::string_view what = "file");

// The whole file as bytes, after CheckInputFile; opened with O_NONBLOCK and checked again on
// the open descriptor, so a file swapped for a FIFO in between cannot block either.
// InputError (naming the path) if it cannot be read, is empty, or grows past `max_bytes`.
std::string ReadTextFile(const std::filesystem::path& path,
                         std::uintmax_t max_bytes = kMaxInputBytes);

// An input file opened for reading piece by piece (a campaign's journal and rows, which may be
// larger than memory), checked as ReadTextFile checks: CheckInputFile, then opened with
// O_NONBLOCK and checked again on the descriptor, so a FIFO, a folder or a device is refused
// (InputError naming the path) instead of blocking. Owns the descriptor.
class InputFile {
 public:
  explicit InputFile(const std::filesystem::path& path, std::uintmax_t max_bytes = kMaxInputBytes,
                     std::string_view what = "file");
  ~InputFile();
  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&&) = delete;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  int fd() const { return fd_; }
  std::uintmax_t size() const { return size_; }  // when opened

 private:
  int fd_ = -1;
  std::uintmax_t size_ = 0;
};

// No size cap: for the files a command writes and later reads back (a campaign's journal).
inline constexpr std::uintmax_t kAnySize = ~std::uintmax_t{0};

// What an existing path is, following symbolic links (device and inode), to tell whether two
// names are one file; nullopt if it does not exist.
struct FileId {
  dev_t device = 0;
  ino_t inode = 0;
  bool operator==(const FileId&) const = default;
  auto operator<=>(const FileId&) const = default;
};
std::optional<FileId> IdentifyFile(const std::filesystem::path& path);

// "a folder", "a FIFO (named pipe)", "a character device", ... for an st_mode.
std::string DescribeFileType(mode_t mode);

// Writes one file as a set of one (output_set.h): a temporary beside it, renamed over it.
// `flag` names the option in messages. InputError if the path is unusable (a folder, a
// socket, an uncreatable folder), OutputError if writing fails; nothing is replaced then.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents,
                         const std::string& flag = "output");

// Makes SIGINT, SIGTERM, SIGHUP and SIGPIPE remove every temporary and staging folder being
// written (output_set.h) before the process dies of the signal. Call once at start-up.
void InstallInterruptCleanup();

// Makes file descriptors 0, 1 and 2 exist, at start-up: a closed one is replaced by /dev/null
// opened read-only, so that nothing opened later becomes fd 1 and takes what was meant for
// stdout, and writing to a closed stdout fails visibly (FlushStdout()) instead of silently.
void ReserveStandardDescriptors();

// Flushes std::cout and stdout; OutputError ("stdout") if anything written to them was lost
// (a full disk, /dev/full, a closed descriptor, a reader that went away).
void FlushStdout();

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_FILES_H_
