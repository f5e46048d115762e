#include "bench/io/output_set.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "bench/io/input_error.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

enum class Destination {
  kReplace,  // a regular file, or nothing yet: temporary + rename
  kDirect,   // a FIFO or a character device: opened and written
  kStdout,   // this process's stdout (a pipe or a redirected file): written to fd 1
};

// Every commit of this process, one at a time: flock(2) locks belong to open file
// descriptions, so two threads of one process would otherwise wait on each other's lock as if
// it were another eodbench's.
std::mutex g_commit_mutex;
// Folders whose orphans this process already removed (under g_commit_mutex).
std::set<FileId> g_swept_folders;

std::string Shown(const fs::path& path) {
  std::string s = path.string();
  if (s.size() > 80) s = s.substr(0, 60) + "..." + s.substr(s.size() - 17);
  return s;
}

std::string Reason(int error) { return std::strerror(error); }

// "out", "out/" and "./out" are one folder.
fs::path Normal(const fs::path& folder) {
  fs::path p = (folder.empty() ? fs::path(".") : folder).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p.empty() ? fs::path(".") : p;
}

fs::path FolderOf(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

void CheckName(const fs::path& path, const std::string& flag, bool file) {
  if (path.empty()) {
    throw InputError(
        "command line", flag,
        std::string("expected a ") + (file ? "file" : "folder") + " name, got an empty one");
  }
  if (path.native().size() >= PATH_MAX) {
    throw InputError(Shown(path), flag,
                     "the path is " + std::to_string(path.native().size()) +
                         " bytes long; at most " + std::to_string(PATH_MAX - 1) + " are allowed");
  }
  for (const fs::path& part : path) {
    if (part.native().size() > NAME_MAX) {
      throw InputError(Shown(path), flag,
                       "a name on the path is " + std::to_string(part.native().size()) +
                           " bytes long; at most " + std::to_string(NAME_MAX) + " are allowed");
    }
  }
  if (file) {
    const fs::path name = path.filename();
    if (name.empty() || name == "." || name == "..") {
      throw InputError(Shown(path), flag, "expected a file name, got a folder path");
    }
  }
}

// The folder an output goes into can be written: it is a writable folder, or it does not
// exist and its nearest existing ancestor is a writable folder (so it can be created).
void CheckWritableFolder(const fs::path& folder, const std::string& flag) {
  fs::path probe = folder.empty() ? fs::path(".") : folder;
  for (int guard = 0; guard < 4096; ++guard) {
    struct stat st {};
    if (::stat(probe.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) {
        throw InputError(Shown(probe), flag,
                         "expected a folder, found " + DescribeFileType(st.st_mode));
      }
      if (::access(probe.c_str(), W_OK | X_OK) != 0) {
        throw InputError(Shown(probe), flag, "cannot write into this folder: " + Reason(errno));
      }
      return;
    }
    const int error = errno;
    if (error != ENOENT && error != ENOTDIR) {
      throw InputError(Shown(probe), flag, "cannot reach this folder: " + Reason(error));
    }
    const fs::path parent = probe.has_parent_path() && probe.parent_path() != probe
                                ? probe.parent_path()
                                : fs::path(".");
    if (parent == probe) break;
    probe = parent;
  }
  throw InputError(Shown(folder), flag, "cannot reach this folder");
}

bool IsStdout(const struct stat& st) {
  struct stat out {};
  if (::fstat(STDOUT_FILENO, &out) != 0) return false;
  // A terminal or /dev/null is opened again like any device; a pipe or a redirected file is
  // written through fd 1 itself, at its current offset.
  return (S_ISFIFO(out.st_mode) || S_ISREG(out.st_mode)) && out.st_dev == st.st_dev &&
         out.st_ino == st.st_ino;
}

void WriteAll(int fd, std::string_view contents, int* error) {
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      *error = errno;
      return;
    }
    written += static_cast<size_t>(n);
  }
}

// The replaced file's permission bits (and owner, where allowed), or a new file's mode.
void TakeModeOf(const fs::path& destination, const std::string& temporary) {
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  struct stat old {};
  if (::lstat(destination.c_str(), &old) == 0 && S_ISREG(old.st_mode)) {
    if (::fchown(fd, old.st_uid, old.st_gid) != 0) {
      // Not permitted (not root, or another owner): the new file is ours, as with any writer.
    }
    ::fchmod(fd, old.st_mode & 0777);
  } else {
    ::fchmod(fd, NewFileMode());
  }
  ::close(fd);
}

class FolderLock {
 public:
  explicit FolderLock(const fs::path& folder) : folder_(folder) {
    fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0) {
      throw OutputError(Shown(folder), "", "cannot open the folder to lock it: " + Reason(errno));
    }
    struct stat st {};
    if (::fstat(fd_, &st) == 0) id_ = FileId{st.st_dev, st.st_ino};
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the flock
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  void Lock() {
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    if (errno != EWOULDBLOCK) return;  // no flock on this file system: commit unlocked
    std::cerr << "eodbench: waiting for another eodbench that is writing into " << Shown(folder_)
              << "\n";
    while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  void Sync() const { ::fsync(fd_); }
  const FileId& id() const { return id_; }
  const fs::path& folder() const { return folder_; }

 private:
  fs::path folder_;
  int fd_ = -1;
  FileId id_;
};

}  // namespace

struct OutputSet::Output {
  fs::path path;
  std::string flag;
  fs::path folder;
  Destination destination = Destination::kReplace;
  std::string temporary;  // kReplace: the temporary (Put) or the staged file
  RegisteredTemporary guard;
  bool put = false;
  std::string contents;  // kDirect, kStdout
};

struct OutputSet::Staging {
  fs::path folder;  // Normal() of the folder its files go into
  std::string path;
  RegisteredTemporary guard;
};

// A folder this set created, registered so that an interrupt removes it too if it is still
// empty (a staging folder in it is removed first).
struct OutputSet::CreatedFolder {
  std::string path;
  RegisteredTemporary guard;
};

OutputSet::OutputSet() = default;

OutputSet::~OutputSet() {
  if (!committed_) Abandon();
}

void OutputSet::Abandon() {
  for (auto& out : outputs_) {
    if (out->put && !out->temporary.empty()) ::unlink(out->temporary.c_str());
    out->guard.Release();
  }
  for (auto& staging : staging_) {
    std::error_code ec;
    fs::remove_all(staging->path, ec);
    staging->guard.Release();
  }
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) {
    ::rmdir((*it)->path.c_str());  // only if still empty
    (*it)->guard.Release();
  }
}

void OutputSet::AddInput(const fs::path& path) {
  if (const std::optional<FileId> id = IdentifyFile(path)) {
    inputs_.push_back(*id);
    input_names_.push_back(path.string());
  }
}

void OutputSet::AddFolder(const fs::path& folder, const std::string& flag) {
  CheckName(folder, flag, false);
  CheckWritableFolder(folder, flag);
}

size_t OutputSet::AddFile(const fs::path& path, const std::string& flag) {
  CheckName(path, flag, true);
  auto out = std::make_unique<Output>();
  out->path = path;
  out->flag = flag;
  out->folder = FolderOf(path);
  std::optional<FileId> id;
  struct stat link {};
  if (::lstat(path.c_str(), &link) == 0) {
    struct stat st = link;
    // A dangling symbolic link is replaced like a missing file.
    const bool target = !S_ISLNK(link.st_mode) || ::stat(path.c_str(), &st) == 0;
    if (target) {
      id = FileId{st.st_dev, st.st_ino};
      if (IsStdout(st)) {
        out->destination = Destination::kStdout;
      } else if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
        out->destination = Destination::kDirect;
      } else if (S_ISDIR(st.st_mode)) {
        throw InputError(Shown(path), flag, "expected a file to write, found a folder");
      } else if (!S_ISREG(st.st_mode)) {
        throw InputError(Shown(path), flag,
                         "expected a regular file, a FIFO or a character device to write, found " +
                             DescribeFileType(st.st_mode));
      }
      for (size_t i = 0; i < inputs_.size(); ++i) {
        if (inputs_[i] == *id) {
          throw InputError(Shown(path), flag,
                           "is also an input of this command (" + Shown(input_names_[i]) +
                               "); expected an output that is not read");
        }
      }
    }
    if (out->destination == Destination::kReplace) {
      CheckWritableFolder(out->folder, flag);
    } else if (::access(path.c_str(), W_OK) != 0) {
      throw InputError(Shown(path), flag, "cannot write: " + Reason(errno));
    }
  } else if (errno == ENOENT || errno == ENOTDIR) {
    CheckWritableFolder(out->folder, flag);
  } else {
    throw InputError(Shown(path), flag, "cannot reach it: " + Reason(errno));
  }
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec).lexically_normal();
  for (const auto& other : outputs_) {
    const bool same_name = fs::absolute(other->path, ec).lexically_normal() == absolute;
    const std::optional<FileId> other_id = IdentifyFile(other->path);
    if (same_name || (id && other_id && *id == *other_id)) {
      throw InputError(Shown(path), flag,
                       "is also the output of " + other->flag + "; expected two different files");
    }
  }
  outputs_.push_back(std::move(out));
  return outputs_.size() - 1;
}

void OutputSet::AddFolderOfOutputs(const fs::path& folder, const std::string& flag,
                                   bool (*is_output)(std::string_view name)) {
  AddFolder(folder, flag);
  const std::optional<FileId> folder_id = IdentifyFile(folder);
  if (!folder_id) return;  // created later: nothing is in it yet, so nothing else is one of them
  std::vector<std::pair<fs::path, std::string>> others;  // every input and output: its flag
  for (size_t i = 0; i < inputs_.size(); ++i) others.emplace_back(input_names_[i], "an input");
  for (const auto& out : outputs_) others.emplace_back(out->path, "the output of " + out->flag);
  const auto refuse = [&](const fs::path& path, const std::string& what) {
    throw InputError(Shown(path), flag,
                     "is " + what + " and a file that " + flag +
                         " writes or removes in its folder; expected another name or folder");
  };
  for (const auto& [path, what] : others) {
    if (is_output(path.filename().string()) && IdentifyFile(FolderOf(path)) == folder_id) {
      refuse(path, what);
    }
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!is_output(entry.path().filename().string())) continue;
    const std::optional<FileId> id = IdentifyFile(entry.path());
    for (const auto& [path, what] : others) {
      if (id && IdentifyFile(path) == id)
        refuse(entry.path(), "one file with " + path.string() + ", " + what + ",");
    }
  }
}

bool OutputSet::WritesToStdout() const {
  return std::any_of(outputs_.begin(), outputs_.end(),
                     [](const auto& out) { return out->destination == Destination::kStdout; });
}

OutputSet::Output& OutputSet::Find(size_t index) {
  if (index >= outputs_.size()) throw std::logic_error("OutputSet: no output with that index");
  return *outputs_[index];
}

void OutputSet::CreateFolders(const fs::path& folder) {
  std::vector<fs::path> missing;
  for (fs::path p = Normal(folder); !p.empty() && p != "." && p != p.root_path();
       p = p.parent_path()) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) break;
    missing.push_back(p);
    if (!p.has_parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) {
      auto created = std::make_unique<CreatedFolder>();
      created->path = it->string();
      created->guard.Register(created->path.c_str(), RegisteredTemporary::Kind::kEmptyFolder);
      created_folders_.push_back(std::move(created));
    } else if (errno != EEXIST) {
      throw OutputError(Shown(*it), "", "cannot create the folder: " + Reason(errno));
    }
  }
}

void OutputSet::Put(size_t index, std::string_view contents) {
  Output& out = Find(index);
  if (out.put) throw std::logic_error("OutputSet: " + out.path.string() + " was put twice");
  if (out.destination != Destination::kReplace) {
    out.contents.assign(contents);
    out.put = true;
    return;
  }
  CreateFolders(out.folder);
  const int fd = CreateTemporaryFile(out.folder, &out.temporary);
  if (fd < 0) {
    throw OutputError(Shown(out.path), out.flag,
                      "cannot create a temporary file beside it: " + Reason(errno));
  }
  out.guard.Register(out.temporary.c_str(), RegisteredTemporary::Kind::kFile);
  out.put = true;
  int error = 0;
  WriteAll(fd, contents, &error);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(out.temporary.c_str());
    out.guard.Release();
    out.put = false;
    throw OutputError(Shown(out.path), out.flag, "cannot write: " + Reason(error));
  }
}

fs::path OutputSet::StagingFolder(const fs::path& folder) {
  CreateFolders(folder);
  auto staging = std::make_unique<Staging>();
  staging->folder = Normal(folder);
  staging->path = CreateStagingFolder(folder).string();
  if (staging->path.empty()) {
    throw OutputError(Shown(folder), "", "cannot create a staging folder in it: " + Reason(errno));
  }
  staging->guard.Register(staging->path.c_str(), RegisteredTemporary::Kind::kFolder);
  staging_.push_back(std::move(staging));
  return staging_.back()->path;
}

void OutputSet::Commit() {
  if (committed_) throw std::logic_error("OutputSet: committed twice");
  const std::lock_guard<std::mutex> commit_lock(g_commit_mutex);
  // Outputs that another writer put into a staging folder by their final names.
  for (auto& out : outputs_) {
    if (out->put) continue;
    const Staging* staging = nullptr;
    for (const auto& s : staging_) {
      if (s->folder == Normal(out->folder)) staging = s.get();
    }
    if (staging == nullptr) {
      throw std::logic_error("OutputSet: nothing was written for " + out->path.string());
    }
    const std::string staged = (fs::path(staging->path) / out->path.filename()).string();
    struct stat st {};
    if (::lstat(staged.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
      throw std::logic_error("OutputSet: " + out->path.filename().string() +
                             " was not written into the staging folder");
    }
    if (out->destination == Destination::kReplace) {
      out->temporary = staged;
    } else {
      // A FIFO or a device among the staged names: its contents are written to it directly.
      std::ifstream in(staged, std::ios::binary);
      std::ostringstream contents;
      contents << in.rdbuf();
      out->contents = contents.str();
      out->put = true;
    }
  }

  // 1. FIFOs, devices and stdout, in order: these cannot be atomic, and a FIFO's open waits
  //    for its reader, so it happens before anything else is held.
  for (auto& out : outputs_) {
    int error = 0;
    if (out->destination == Destination::kStdout) {
      FlushStdout();
      WriteAll(STDOUT_FILENO, out->contents, &error);
    } else if (out->destination == Destination::kDirect) {
      const int fd = ::open(out->path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (fd < 0) {
        error = errno;
      } else {
        WriteAll(fd, out->contents, &error);
        if (::close(fd) != 0 && error == 0) error = errno;
      }
    } else {
      continue;
    }
    if (error != 0)
      throw OutputError(Shown(out->path), out->flag, "cannot write: " + Reason(error));
  }

  // 2. Lock every destination folder, in a fixed order; remove orphans there.
  std::vector<std::unique_ptr<FolderLock>> locks;
  for (const auto& out : outputs_) {
    if (out->destination != Destination::kReplace) continue;
    auto lock = std::make_unique<FolderLock>(out->folder);
    const bool seen = std::any_of(locks.begin(), locks.end(),
                                  [&](const auto& l) { return l->id() == lock->id(); });
    if (!seen) locks.push_back(std::move(lock));
  }
  std::sort(locks.begin(), locks.end(),
            [](const auto& a, const auto& b) { return a->id() < b->id(); });
  for (auto& lock : locks) {
    lock->Lock();
    if (g_swept_folders.insert(lock->id()).second) RemoveOrphanTemporaries(lock->folder());
  }

  // 3. The renames, back to back, with interrupts held until the set is complete.
  {
    const BlockInterrupts hold;
    for (const auto& out : outputs_) {
      if (out->destination != Destination::kReplace) continue;
      struct stat st {};
      if (::lstat(out->path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode)) {
        throw OutputError(
            Shown(out->path), out->flag,
            "became " + DescribeFileType(st.st_mode) + " while eodbench ran; nothing was replaced");
      }
      TakeModeOf(out->path, out->temporary);
    }
    for (auto& out : outputs_) {
      if (out->destination != Destination::kReplace) continue;
      if (::rename(out->temporary.c_str(), out->path.c_str()) != 0) {
        throw OutputError(Shown(out->path), out->flag, "cannot replace it: " + Reason(errno));
      }
      out->guard.Release();
      out->temporary.clear();
    }
    for (const auto& lock : locks) lock->Sync();
    for (auto& staging : staging_) {
      std::error_code ec;
      fs::remove_all(staging->path, ec);  // staged files nobody declared: not outputs
      staging->guard.Release();
    }
    staging_.clear();
  }
  for (auto& created : created_folders_) created->guard.Release();
  committed_ = true;
}

void WriteFileAtomically(const fs::path& path, std::string_view contents, const std::string& flag) {
  OutputSet set;
  const size_t index = set.AddFile(path, flag);
  set.Put(index, contents);
  set.Commit();
}

}  // namespace eodbench
