#ifndef EODBENCH_BENCH_RENDER_VIDEO_H_
#define EODBENCH_BENCH_RENDER_VIDEO_H_

#include <filesystem>
#include <optional>
#include <string_view>

namespace eodbench {

// The executable `program` as found on PATH, or nullopt. eodbench never installs ffmpeg;
// on Debian: apt-get install ffmpeg.
std::optional<std::filesystem::path> FindOnPath(std::string_view program);

// Encodes `frames_dir`/frame_%05d.png, shown at `fps`, into `out` with `ffmpeg` (H.264 in
// yuv420p for players' sake; odd sizes are padded by one pixel). The container follows
// out's extension. ffmpeg writes to a temporary beside `out`, renamed over it on success.
// @throws std::runtime_error with ffmpeg's exit status if it fails (the temporary removed).
void EncodeVideo(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames_dir,
                 double fps, const std::filesystem::path& out);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_VIDEO_H_
