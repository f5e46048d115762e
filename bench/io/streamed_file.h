#ifndef EODBENCH_BENCH_IO_STREAMED_FILE_H_
#define EODBENCH_BENCH_IO_STREAMED_FILE_H_

#include <filesystem>
#include <string>
#include <string_view>

#include "bench/io/temporaries.h"

namespace eodbench {

// A file written in pieces to one of bench/io's temporaries beside it (a random name, created
// exclusively, removed on Ctrl-C, cleaned up by the next run if this one is killed), renamed
// into place by Commit(). For outputs too big to hold in memory (a campaign's runs.csv).
class StreamedFile {
 public:
  // @throws OutputError (exit 2) naming the file if the temporary cannot be created.
  explicit StreamedFile(std::filesystem::path path);
  ~StreamedFile();  // without Commit(), the temporary goes and the file is left as it was
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  // @throws OutputError (exit 2) naming the file on a failed write.
  void Write(std::string_view text);
  // fsync, close and rename into place. @throws OutputError (exit 2) naming the file.
  void Commit();

 private:
  std::filesystem::path path_;
  std::string temporary_;
  RegisteredTemporary guard_;
  int fd_ = -1;
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_STREAMED_FILE_H_
