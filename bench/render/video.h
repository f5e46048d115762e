#ifndef EODBENCH_BENCH_RENDER_VIDEO_H_
#define EODBENCH_BENCH_RENDER_VIDEO_H_

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/render/image.h"
#include "bench/render/job_queue.h"

namespace eodbench {

// The executable `program` as found on PATH, or nullopt. eodbench never installs ffmpeg;
// on Debian: apt-get install ffmpeg.
std::optional<std::filesystem::path> FindOnPath(std::string_view program);

// Whether `extension` (".mp4") names a container that the command below writes H.264 into:
// .mp4, .m4v, .mkv, .mov, .avi (in any case). Anything else (.json, .png, none) is refused
// before rendering, so that a slip of the keyboard cannot turn an input into a video.
bool IsVideoExtension(std::string_view extension);
inline constexpr const char* kVideoExtensions = ".mp4, .m4v, .mkv, .mov, .avi";

// A video encoded by ffmpeg from frames streamed to its stdin as raw RGB (no image files):
//
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -framerate FPS -i -  -c:v libx264
//          -pix_fmt yuv420p [odd sizes padded by one pixel] -y TEMPORARY
//
// H.264 in yuv420p for players' sake; the container follows out's extension. TEMPORARY is a
// new file beside `out` made with mkstemps (a random name, created exclusively: nothing that
// was there before, such as a symlink planted by someone else, is followed), renamed over
// `out` by Finish once ffmpeg has succeeded. Until then SIGINT, SIGTERM and SIGHUP kill ffmpeg
// and remove the temporary before the signal takes its course (whatever handled it before,
// e.g. InstallInterruptCleanup's, still runs), so Ctrl-C leaves no partial video. One
// VideoStream at a time per process.
//
// Frames are written to the pipe by a background thread, in order, so that the GL thread
// can draw the next one meanwhile; at most a few wait.
class VideoStream {
 public:
  // Starts ffmpeg. @throws std::invalid_argument for a size or rate that is not positive, or
  //   an `out` without an extension; std::runtime_error if the temporary or ffmpeg cannot be
  //   made, or another VideoStream exists.
  VideoStream(const std::filesystem::path& ffmpeg, const std::filesystem::path& out, int width,
              int height, double fps);
  // Without a successful Finish: kills ffmpeg and removes the temporary; `out` is untouched.
  ~VideoStream();
  VideoStream(const VideoStream&) = delete;
  VideoStream& operator=(const VideoStream&) = delete;

  // Queues the next frame (width x height, as given at construction). @throws
  //   std::invalid_argument for another size, std::runtime_error if ffmpeg stopped reading.
  void Push(Image image);
  // Ends the stream, waits for ffmpeg and puts the video in place (fsync'ed, then renamed).
  // @throws std::runtime_error with ffmpeg's exit status if it failed (the temporary removed).
  void Finish();

  // What ffmpeg is run with: argv[0] = ffmpeg, the last argument the output file.
  static std::vector<std::string> Arguments(const std::filesystem::path& ffmpeg, int width,
                                            int height, double fps,
                                            const std::filesystem::path& output);

 private:
  void Start(const std::filesystem::path& ffmpeg, double fps);
  void WriteFrame(const Image& image);
  int Wait();      // reaps ffmpeg: its wait status
  int EndInput();  // closes ffmpeg's stdin and waits for it: its wait status
  std::string Failure(int status) const;
  // kills ffmpeg if it runs, removes the temporary if it is there, restores the handlers
  void Release();

  std::filesystem::path out_;
  std::string temporary_;  // what the signal handler unlinks: its c_str() lives as long as this
  int width_;
  int height_;
  bool owns_slot_ = true;  // the process's one VideoStream
  pid_t pid_ = -1;
  int pipe_ = -1;    // ffmpeg's stdin
  JobQueue writer_;  // last: its thread writes to pipe_, so it is joined first
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_VIDEO_H_
