#ifndef EODBENCH_BENCH_RENDER_FRAME_SCHEDULE_H_
#define EODBENCH_BENCH_RENDER_FRAME_SCHEDULE_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "bench/runner/simulation.h"

namespace eodbench {

// The instants (s) the frames of a run show: k / fps for k = 0, 1, ... while <= t_end, and
// t_end itself when it is not on that grid, so the first frame is t = 0 and the last the end.
// @throws std::invalid_argument unless fps > 0 and t_end >= 0.
std::vector<double> FrameTimes(double t_end, double fps);

// The row of `trace` (non-empty, times increasing) nearest in time to t.
size_t NearestRow(const Trace& trace, double t);

// "frame_00042.png": five digits, the pattern ffmpeg is given.
std::string FrameFileName(size_t index);
inline constexpr const char* kFramePattern = "frame_%05d.png";
// Whether `name` is a frame's file name (frame_ and five or more digits, .png): what a render
// writes into its --out folder, or removes from it when numbered past the run's last frame.
bool IsFrameFileName(std::string_view name);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_FRAME_SCHEDULE_H_
