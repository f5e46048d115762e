#ifndef EODBENCH_BENCH_RENDER_RUN_PICTURES_H_
#define EODBENCH_BENCH_RENDER_RUN_PICTURES_H_

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

#include "bench/render/arm_renderer.h"
#include "bench/render/image.h"
#include "bench/runner/simulation.h"

namespace eodbench {

// What a picture of a run says it is.
struct RunLabels {
  std::string scenario;    // e.g. "exp3"
  std::string controller;  // e.g. "abftsmc"
};

// The frames of a recorded run: `out`/frame_00000.png ... at FrameTimes(trace end, fps), each
// the row nearest that instant, the arm at q with a ghost at qd and a caption (scenario,
// controller, t). Frame files in `out` numbered past this run's last (from an earlier,
// longer render) are removed, so `out` and ffmpeg's pattern hold exactly this run.
// Returns the number of frames. @throws std::runtime_error if a file cannot be written.
size_t WriteRunFrames(ArmRenderer& renderer, const Trace& trace, const RunLabels& labels,
                      double fps, const std::filesystem::path& out);

// Fig. 19: the arm at the rows nearest `times` (s, increasing, non-empty) in one image, the
// end effector's path between the first and last of them, its reference path (dashed) with a
// dot at each instant, and a ghost at the last instant's reference.
Image RunSequence(ArmRenderer& renderer, const Trace& trace, const RunLabels& labels,
                  std::span<const double> times);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_RUN_PICTURES_H_
