#ifndef EODBENCH_BENCH_IO_TEMPORARIES_H_
#define EODBENCH_BENCH_IO_TEMPORARIES_H_

// The temporary files and staging folders of output_set.h: how they are named and created,
// the registry the signal handler empties, and the clean-up of those a killed run left.
//
// Names: ".eodbench-tmp-<pid>-XXXXXX", X random (mkostemp / mkdtemp), in the folder of the
// file they will replace. They are created with O_CREAT | O_EXCL, so a file or symbolic link
// planted at any name is never opened, followed or reused, and the random part makes the name
// unpredictable. The pid in the name tells whose they are.

#include <signal.h>
#include <sys/types.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace eodbench {

inline constexpr const char* kTemporaryPrefix = ".eodbench-tmp-";

// Registers a path that the SIGINT/SIGTERM/SIGHUP/SIGPIPE handler of InstallInterruptCleanup()
// removes (a file, or a folder with the files in it) for as long as the guard lives. The
// path's storage must outlive the guard.
class RegisteredTemporary {
 public:
  // kEmptyFolder: a folder made for outputs, removed (after the others) only if empty.
  enum class Kind { kFile, kFolder, kEmptyFolder };
  RegisteredTemporary() = default;
  RegisteredTemporary(const char* path, Kind kind) { Register(path, kind); }
  ~RegisteredTemporary() { Release(); }
  RegisteredTemporary(const RegisteredTemporary&) = delete;
  RegisteredTemporary& operator=(const RegisteredTemporary&) = delete;

  // Registers `path` (releasing what was registered before).
  void Register(const char* path, Kind kind);
  // Unregisters (the path was renamed into place or removed).
  void Release();

 private:
  std::atomic<const char*>* slot_ = nullptr;
};

// Creates a new, empty temporary file in `folder` (mode 0600, O_CLOEXEC); returns its
// descriptor and sets *path. -1 with errno set on failure.
int CreateTemporaryFile(const std::filesystem::path& folder, std::string* path);

// Creates a new, empty staging folder (mode 0700) in `folder`; returns its path, or an empty
// path with errno set on failure.
std::filesystem::path CreateStagingFolder(const std::filesystem::path& folder);

// The pid in a name of ours, or -1 if `name` is not one.
pid_t TemporaryOwner(const std::string& name);

// Removes the temporaries and staging folders in `folder` whose owner is not a live process
// (a run killed by SIGKILL, a crash, a power cut): only names of ours, never this process's,
// never those of a process that is alive. Returns how many were removed.
int RemoveOrphanTemporaries(const std::filesystem::path& folder);

// 0666 & ~umask: the mode of a new output file, as open(2) would give it.
mode_t NewFileMode();

// 0777 & ~umask: the mode of a new folder, as mkdir(2) would give it (a staging folder is
// created 0700 and given this mode before it takes its final name).
mode_t NewFolderMode();

// Blocks SIGINT, SIGTERM, SIGHUP and SIGPIPE in this thread for the guard's lifetime: a
// signal that arrives meanwhile is delivered when the guard ends.
class BlockInterrupts {
 public:
  BlockInterrupts();
  ~BlockInterrupts();
  BlockInterrupts(const BlockInterrupts&) = delete;
  BlockInterrupts& operator=(const BlockInterrupts&) = delete;

 private:
  bool restore_ = false;
  sigset_t saved_{};
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IO_TEMPORARIES_H_
