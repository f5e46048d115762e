#include "bench/io/temporaries.h"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string_view>
#include <vector>

#include "bench/io/files.h"

namespace eodbench {
namespace {

// Paths being written right now. Fixed storage, lock-free: the signal handler reads it. More
// than the threads of the widest `tables --jobs` plus a few staging folders.
std::array<std::atomic<const char*>, 1024> g_files{};
std::array<std::atomic<const char*>, 64> g_folders{};
std::array<std::atomic<const char*>, 64> g_created_folders{};  // parents before children

constexpr int kInterrupts[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

// Removes every entry of a staging folder (files only: nothing else is put there). Only
// async-signal-safe calls: open, getdents64, unlinkat, close.
void RemoveFolderContents(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return;
  alignas(8) static char buffer[8192];  // the handler blocks its own signals: no re-entry
  for (int pass = 0; pass < 8; ++pass) {
    bool removed = false;
    ::lseek(fd, 0, SEEK_SET);
    ssize_t n;
    while ((n = ::getdents64(fd, buffer, sizeof(buffer))) > 0) {
      for (ssize_t at = 0; at < n;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + at);
        const char* name = entry->d_name;
        const bool dots =
            name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
        if (!dots && ::unlinkat(fd, name, 0) == 0) removed = true;
        at += entry->d_reclen;
      }
    }
    if (!removed) break;
  }
  ::close(fd);
}

extern "C" void RemoveTemporariesAndReraise(int signal_number) {
  const int saved_errno = errno;
  for (auto& slot : g_files) {
    if (const char* path = slot.load()) ::unlink(path);
  }
  for (auto& slot : g_folders) {
    if (const char* path = slot.load()) {
      RemoveFolderContents(path);
      ::rmdir(path);
    }
  }
  // Children first (a reused slot can break that order: more passes); rmdir leaves a folder
  // that is not empty.
  for (int pass = 0; pass < 8; ++pass) {
    bool removed = false;
    for (auto it = g_created_folders.rbegin(); it != g_created_folders.rend(); ++it) {
      if (const char* path = it->load()) removed = ::rmdir(path) == 0 || removed;
    }
    if (!removed) break;
  }
  errno = saved_errno;
  // Die of the signal, as the caller expects (exit status 128 + n in a shell).
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

mode_t ReadUmask() {
  // /proc/self/status has it without changing it (umask(2) can only be read by setting it).
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) {
      return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8) & 0777);
    }
  }
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  const mode_t mask = ::umask(077);
  ::umask(mask);
  return mask;
}

}  // namespace

void RegisteredTemporary::Register(const char* path, Kind kind) {
  Release();
  auto claim = [&](auto& slots) {
    for (auto& slot : slots) {
      const char* expected = nullptr;
      if (slot.compare_exchange_strong(expected, path)) {
        slot_ = &slot;
        return;
      }
    }
  };
  if (kind == Kind::kFolder) {
    claim(g_folders);
  } else if (kind == Kind::kEmptyFolder) {
    claim(g_created_folders);
  } else {
    claim(g_files);
  }
  // Every slot taken: the file is still removed by its owner's destructor, just not on Ctrl-C;
  // the next run into the folder removes it as an orphan.
}

void RegisteredTemporary::Release() {
  if (slot_ != nullptr) slot_->store(nullptr);
  slot_ = nullptr;
}

void InstallInterruptCleanup() {
  struct sigaction action {};
  action.sa_handler = RemoveTemporariesAndReraise;
  sigemptyset(&action.sa_mask);
  for (int s : kInterrupts) sigaddset(&action.sa_mask, s);
  for (int s : kInterrupts) ::sigaction(s, &action, nullptr);
}

int CreateTemporaryFile(const std::filesystem::path& folder, std::string* path) {
  std::string name =
      (folder / (kTemporaryPrefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd >= 0) *path = std::move(name);
  return fd;
}

std::filesystem::path CreateStagingFolder(const std::filesystem::path& folder) {
  std::string name =
      (folder / (kTemporaryPrefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  if (::mkdtemp(name.data()) == nullptr) return {};
  return name;
}

pid_t TemporaryOwner(const std::string& name) {
  const std::string_view prefix = kTemporaryPrefix;
  if (name.rfind(prefix, 0) != 0) return -1;
  size_t at = prefix.size();
  long long pid = 0;
  const size_t digits = at;
  while (at < name.size() && std::isdigit(static_cast<unsigned char>(name[at])) &&
         at - digits < 10) {
    pid = pid * 10 + (name[at] - '0');
    ++at;
  }
  if (at == digits || at >= name.size() || name[at] != '-') return -1;
  ++at;
  if (name.size() - at != 6) return -1;  // mkostemp's and mkdtemp's XXXXXX
  for (; at < name.size(); ++at) {
    if (!std::isalnum(static_cast<unsigned char>(name[at]))) return -1;
  }
  return pid > 0 && pid <= 0x7fffffff ? static_cast<pid_t>(pid) : -1;
}

int RemoveOrphanTemporaries(const std::filesystem::path& folder) {
  int removed = 0;
  std::error_code ec;
  std::vector<std::filesystem::path> orphans;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const pid_t owner = TemporaryOwner(it->path().filename().string());
    if (owner <= 0 || owner == ::getpid()) continue;
    // Alive (or alive and someone else's: EPERM) means in use.
    if (::kill(owner, 0) == 0 || errno != ESRCH) continue;
    orphans.push_back(it->path());
  }
  for (const std::filesystem::path& orphan : orphans) {
    std::error_code remove_ec;
    // remove_all removes a symbolic link itself, never what it points to.
    if (std::filesystem::remove_all(orphan, remove_ec) > 0 && !remove_ec) ++removed;
  }
  return removed;
}

mode_t NewFolderMode() {
  static const mode_t mode = 0777 & ~ReadUmask();
  return mode;
}

mode_t NewFileMode() {
  static const mode_t mask = ReadUmask();
  return 0666 & ~mask;
}

BlockInterrupts::BlockInterrupts() {
  sigset_t block;
  sigemptyset(&block);
  for (int s : kInterrupts) sigaddset(&block, s);
  restore_ = ::pthread_sigmask(SIG_BLOCK, &block, &saved_) == 0;
}

BlockInterrupts::~BlockInterrupts() {
  if (restore_) ::pthread_sigmask(SIG_SETMASK, &saved_, nullptr);
}

}  // namespace eodbench
