#ifndef EODBENCH_BENCH_IO_OUTPUT_SET_H_
#define EODBENCH_BENCH_IO_OUTPUT_SET_H_

// The files one command writes, as one set: checked before anything runs, written beside
// their destinations while it runs, and put in place together at the end.
//
//   OutputSet outputs;
//   outputs.AddInput(scenario_path);                       // every file the command reads
//   const size_t trace = outputs.AddFile(trace_path, "--trace");   // InputError now if unusable
//   ... simulate ...
//   outputs.Put(trace, TraceCsv(...));                     // a complete temporary, on disk
//   outputs.Commit();                                      // every rename, back to back
//
// What it guarantees:
// - Checked up front. AddFile/AddFolder refuse (InputError, exit 2) an empty or over-long name,
//   a folder where a file is expected or a file where a folder is, a socket or block device,
//   a folder that is not writable or cannot be created, two outputs that are one file, and an
//   output that is one of the command's inputs (same device and inode, so hard and symbolic
//   links count). Nothing is created by these checks.
// - Atomic per file, all or nothing per set. Put() writes each file to a temporary in its
//   destination's folder and flushes it to disk (fsync); nothing is replaced until Commit(),
//   which renames every temporary over its destination with SIGINT, SIGTERM, SIGHUP and
//   SIGPIPE held, then fsyncs the folders. A failure or a signal before Commit() replaces
//   nothing and removes every temporary (and the folders the set created, if still empty).
//   Only SIGKILL or a power cut in the middle of Commit()'s renames (microseconds) can leave
//   some files new and others old.
// - Special files. Nothing is ever renamed over something that is not a regular file. A FIFO,
//   a character device (/dev/null, a terminal) or this process's own stdout (/dev/stdout,
//   /dev/fd/1, or the file stdout is redirected to) is written directly, in Commit(), before
//   the renames: what the user asked for, but not atomic. A symbolic link at an output path
//   is replaced by the new file, not followed, unless it leads to one of those.
// - Temporaries are ".eodbench-tmp-<pid>-XXXXXX" (temporaries.h): created with O_EXCL and a
//   random name, so a planted file or symbolic link is never followed or reused.
// - Modes. A replaced file keeps its permission bits (and its owner and group where the
//   process may set them); a new file gets 0666 & ~umask.
// - Locking. Commit() holds an exclusive flock(2) on each destination folder while it
//   renames (folders in a fixed order, so two sets cannot deadlock). A second eodbench
//   committing into the same folder waits, saying so on stderr: two concurrent writers leave
//   one complete set or the other, never a mix. On a file system without flock the set is
//   committed unlocked.
// - Orphans. Under that lock, Commit() removes the temporaries and staging folders a killed
//   run left in the folder: names of ours whose pid is not a live process (temporaries.h).

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/io/files.h"
#include "bench/io/temporaries.h"

namespace eodbench {

class OutputSet {
 public:
  OutputSet();
  // Not committed: removes every temporary and staging folder, and the folders Put() created
  // if they are still empty.
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // A file the command reads. Call for every input before AddFile (missing paths are ignored:
  // they were refused already).
  void AddInput(const std::filesystem::path& path);

  // Checks a folder that `flag` names (--out DIR): an existing writable folder, or one that
  // can be created (its nearest existing ancestor is a writable folder).
  void AddFolder(const std::filesystem::path& folder, const std::string& flag);

  // Checks an output file that `flag` names, as described above, and returns its index.
  size_t AddFile(const std::filesystem::path& path, const std::string& flag);

  // Checks a folder (AddFolder) into which a writer outside the set puts, replaces or removes
  // the files whose names `is_output` accepts (render's frame_NNNNN.png, too many to declare
  // one by one): no input and no output of the set may be such a file in it, by name or by
  // device and inode (a link). Call after every AddInput and AddFile.
  void AddFolderOfOutputs(const std::filesystem::path& folder, const std::string& flag,
                          bool (*is_output)(std::string_view name));

  // True if an output is this process's stdout: the command then prints its own summary on
  // stderr, so that stdout holds only the file.
  bool WritesToStdout() const;

  // The complete contents of output `index`: into a temporary beside it, flushed to disk
  // (creating its folder if needed), or kept in memory for a FIFO, a device or stdout.
  // OutputError if the temporary cannot be written (a full disk, say).
  void Put(size_t index, std::string_view contents);

  // A new private folder inside `folder` (as given to AddFile's paths), for a writer that
  // puts files there by their final names (BuildTables' traces). Commit() moves the ones
  // declared with AddFile into `folder` as if they had been Put().
  std::filesystem::path StagingFolder(const std::filesystem::path& folder);

  // Writes the special outputs, then renames every other into place, as described above.
  // OutputError if a file cannot be written. Every output must have been Put (or staged).
  void Commit();

 private:
  struct Output;
  struct Staging;
  Output& Find(size_t index);
  void CreateFolders(const std::filesystem::path& folder);
  void Abandon();

  std::vector<FileId> inputs_;
  std::vector<std::string> input_names_;
  std::vector<std::unique_ptr<Output>> outputs_;
  std::vector<std::unique_ptr<Staging>> staging_;
  struct CreatedFolder;
  std::vector<std::unique_ptr<CreatedFolder>> created_folders_;  // by this set, parents first
  bool committed_ = false;
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_OUTPUT_SET_H_
