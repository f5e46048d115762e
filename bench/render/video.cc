#include "bench/render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"

extern char** environ;

namespace eodbench {
namespace {

constexpr size_t kFramesInFlight = 4;  // frames waiting for the pipe: ~1 MB each at 640x480
constexpr int kPipeBytes = 1 << 20;    // a whole 640x480 frame fits: one write, one wakeup
constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};

// What the signal handler cleans up: the one VideoStream's ffmpeg and temporary.
std::atomic<bool> g_stream_exists{false};
std::atomic<pid_t> g_ffmpeg{0};
std::atomic<const char*> g_temporary{nullptr};
std::array<struct sigaction, kSignals.size()> g_previous{};

extern "C" void KillFfmpegAndRemoveTemporary(int signal_number) {
  // Only async-signal-safe calls. ffmpeg dies first so that it cannot create the file again.
  if (const pid_t pid = g_ffmpeg.load(); pid > 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
  if (const char* path = g_temporary.load()) ::unlink(path);
  // The signal is blocked while this runs: raised again, it goes to the handler from before
  // (InstallInterruptCleanup's, which re-raises it with the default action) once this returns.
  for (size_t i = 0; i < kSignals.size(); ++i) {
    if (kSignals[i] == signal_number) ::sigaction(signal_number, &g_previous[i], nullptr);
  }
  ::raise(signal_number);
}

void InstallHandlers() {
  struct sigaction action {};
  action.sa_handler = KillFfmpegAndRemoveTemporary;
  sigemptyset(&action.sa_mask);
  for (size_t i = 0; i < kSignals.size(); ++i) {
    ::sigaction(kSignals[i], &action, &g_previous[i]);
    // A signal the process ignores (nohup, a background job) stays ignored.
    if (g_previous[i].sa_handler == SIG_IGN) ::sigaction(kSignals[i], &g_previous[i], nullptr);
  }
}

void RestoreHandlers() {
  for (size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &g_previous[i], nullptr);
}

// A writer to a pipe whose reader died gets EPIPE back rather than a process-killing SIGPIPE.
// SIGPIPE is directed at the writing thread, so blocking it there is enough.
void BlockSigpipe() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

}  // namespace

std::optional<std::filesystem::path> FindOnPath(std::string_view program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream folders{std::string(path)};
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(folder) / program;
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error) &&
        access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return std::nullopt;
}

bool IsVideoExtension(std::string_view extension) {
  std::string lower(extension);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* known : {".mp4", ".m4v", ".mkv", ".mov", ".avi"}) {
    if (lower == known) return true;
  }
  return false;
}

std::vector<std::string> VideoStream::Arguments(const std::filesystem::path& ffmpeg, int width,
                                                int height, double fps,
                                                const std::filesystem::path& output) {
  return {ffmpeg.string(),
          "-hide_banner",
          "-loglevel",
          "error",
          "-f",
          "rawvideo",
          "-pix_fmt",
          "rgb24",
          "-s",
          std::to_string(width) + "x" + std::to_string(height),
          "-framerate",
          FormatExact(fps),  // shortest exact: 29.97, not 29.969999999999999
          "-i",
          "-",
          "-vf",
          "pad=ceil(iw/2)*2:ceil(ih/2)*2",
          "-c:v",
          "libx264",
          "-pix_fmt",
          "yuv420p",
          "-y",
          output.string()};
}

VideoStream::VideoStream(const std::filesystem::path& ffmpeg, const std::filesystem::path& out,
                         int width, int height, double fps)
    : out_(out),
      width_(width),
      height_(height),
      writer_({.workers = 1, .capacity = kFramesInFlight, .on_worker_start = BlockSigpipe}) {
  if (width <= 0 || height <= 0 || !(fps > 0)) {
    throw std::invalid_argument("VideoStream: expected a positive size and frame rate");
  }
  if (out.extension().empty()) {
    throw std::invalid_argument(out.string() + ": expected an extension (.mp4, .mkv, ...): " +
                                "ffmpeg picks the container from it");
  }
  if (g_stream_exists.exchange(true)) {
    throw std::runtime_error("VideoStream: only one at a time");
  }
  try {
    Start(ffmpeg, fps);
  } catch (...) {
    Release();
    throw;
  }
}

void VideoStream::Start(const std::filesystem::path& ffmpeg, double fps) {
  if (!out_.parent_path().empty()) std::filesystem::create_directories(out_.parent_path());
  // .run.partial-XXXXXX.mp4: the extension last, for ffmpeg.
  const std::string extension = out_.extension().string();
  std::filesystem::path pattern = out_;
  pattern.replace_filename("." + out_.stem().string() + ".partial-XXXXXX" + extension);
  std::string name = pattern.string();
  const int fd = ::mkostemps(name.data(), static_cast<int>(extension.size()), O_CLOEXEC);
  if (fd < 0) throw OutputError(out_.string(), "--video", "cannot create a temporary: " + Errno());
  ::fchmod(fd, 0644);  // as the video would have been made; mkstemps gives 0600
  ::close(fd);
  temporary_ = name;
  g_temporary.store(temporary_.c_str());
  InstallHandlers();

  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe: " + Errno());
  pipe_ = ends[1];
  ::fcntl(pipe_, F_SETPIPE_SZ, kPipeBytes);  // only faster; the default 64 KiB works too
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, ends[0], STDIN_FILENO);
  // The signals stay blocked here from before the spawn until the handler knows ffmpeg's pid;
  // ffmpeg itself starts with none blocked.
  sigset_t interrupts, previous, none;
  sigemptyset(&interrupts);
  for (int signal_number : kSignals) sigaddset(&interrupts, signal_number);
  sigemptyset(&none);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  const std::vector<std::string> arguments =
      Arguments(ffmpeg, width_, height_, fps, std::filesystem::path(temporary_));
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  pthread_sigmask(SIG_BLOCK, &interrupts, &previous);
  const int spawned =
      posix_spawn(&pid, ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
  if (spawned == 0) {
    pid_ = pid;
    g_ffmpeg.store(pid);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(ends[0]);
  if (spawned != 0) {
    throw std::runtime_error("could not start " + ffmpeg.string() + ": " + std::strerror(spawned));
  }
}

VideoStream::~VideoStream() { Release(); }

void VideoStream::Release() {
  // ffmpeg first (killed if it still runs): then a write the writer is blocked in fails, and
  // its thread can finish.
  g_ffmpeg.store(0);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    Wait();
  }
  try {
    writer_.Finish();
  } catch (...) {
    // Frames not written because ffmpeg is gone: nothing is kept of them anyway.
  }
  if (pipe_ >= 0) ::close(pipe_);
  pipe_ = -1;
  if (!temporary_.empty()) {
    ::unlink(temporary_.c_str());
    temporary_.clear();
  }
  if (g_temporary.exchange(nullptr) != nullptr) RestoreHandlers();
  if (owns_slot_) g_stream_exists.store(false);
  owns_slot_ = false;
}

int VideoStream::Wait() {
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) {
      status = -1;
      break;
    }
  }
  pid_ = -1;
  return status;
}

int VideoStream::EndInput() {
  ::close(pipe_);  // ffmpeg sees the end of its input: it writes the file's index and exits
  pipe_ = -1;
  // Wait for its exit without reaping it: until then a signal's handler may still kill that
  // pid and be sure it is ffmpeg, not a stranger that got the pid after it.
  siginfo_t info{};
  while (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT) < 0 && errno == EINTR) {
  }
  g_ffmpeg.store(0);
  return Wait();
}

std::string VideoStream::Failure(int status) const {
  return "ffmpeg failed (" +
         (WIFEXITED(status)     ? "exit status " + std::to_string(WEXITSTATUS(status))
          : WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                : "wait status " + std::to_string(status)) +
         ") encoding " + out_.string();
}

void VideoStream::Push(Image image) {
  if (pid_ <= 0) throw std::logic_error("VideoStream::Push after Finish or a failure");
  if (image.width != width_ || image.height != height_) {
    throw std::invalid_argument("VideoStream: a " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " frame in a " +
                                std::to_string(width_) + "x" + std::to_string(height_) + " video");
  }
  auto frame = std::make_shared<const Image>(std::move(image));
  try {
    writer_.Push([this, frame] { WriteFrame(*frame); });
  } catch (const std::exception& error) {
    // ffmpeg stopped reading: its exit status says why better than EPIPE does.
    const std::string failure = Failure(EndInput()) + ": " + error.what();
    Release();
    throw OutputError(out_.string(), "--video", failure);  // a full or read-only disk, say
  }
}

void VideoStream::WriteFrame(const Image& image) {
  const unsigned char* data = image.rgb.data();
  size_t left = image.rgb.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("it stopped reading frames (" + Errno() + ")");
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
}

void VideoStream::Finish() {
  if (pid_ <= 0) throw std::logic_error("VideoStream::Finish after Finish or a failure");
  std::string failure;
  try {
    writer_.Finish();
  } catch (const std::exception& error) {
    failure = error.what();
  }
  const int status = EndInput();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    failure = Failure(status) + (failure.empty() ? "" : ": " + failure);
  } else if (!failure.empty()) {
    failure = "ffmpeg exited 0 encoding " + out_.string() + ", but " + failure;
  } else {
    // On disk before it takes the video's name, as WriteFileAtomically does for every file.
    const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
    const bool synced = fd >= 0 && ::fsync(fd) == 0;
    if (fd >= 0) ::close(fd);
    if (synced && ::rename(temporary_.c_str(), out_.c_str()) == 0) {
      temporary_.clear();  // it is the video now
    } else {
      failure = out_.string() + ": cannot write: " + Errno();
    }
  }
  Release();
  // ffmpeg could not write the video (a full or read-only disk) or it could not be put in place.
  if (!failure.empty()) throw OutputError(out_.string(), "--video", failure);
}

}  // namespace eodbench
