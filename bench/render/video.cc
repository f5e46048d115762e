#include "bench/render/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/render/frame_schedule.h"

extern char** environ;

namespace eodbench {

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

void EncodeVideo(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_dir,
                 double fps, const std::filesystem::path& out) {
  if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path());
  // Keep the extension last: ffmpeg picks the container from it.
  std::string name = ".";  // appended piecewise: GCC 12 warns falsely on "." + string
  name += out.stem().string();
  name += ".partial-" + std::to_string(getpid());
  name += out.extension().string();
  std::filesystem::path partial = out;
  partial.replace_filename(name);
  std::ostringstream rate;
  rate.precision(17);
  rate << fps;
  const std::vector<std::string> arguments = {ffmpeg.string(),
                                              "-hide_banner",
                                              "-loglevel",
                                              "error",
                                              "-y",
                                              "-framerate",
                                              rate.str(),
                                              "-i",
                                              (frames_dir / kFramePattern).string(),
                                              "-vf",
                                              "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                              "-c:v",
                                              "libx264",
                                              "-pix_fmt",
                                              "yuv420p",
                                              partial.string()};
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);

  pid_t pid = 0;
  if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("could not start " + ffmpeg.string());
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) break;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw std::runtime_error(ffmpeg.string() + " failed (status " + std::to_string(status) +
                             ") encoding " + out.string());
  }
  std::filesystem::rename(partial, out);
}

}  // namespace eodbench
