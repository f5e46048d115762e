#ifndef EODBENCH_BENCH_RENDER_RUN_PICTURES_H_
#define EODBENCH_BENCH_RENDER_RUN_PICTURES_H_

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "bench/render/arm_renderer.h"
#include "bench/render/image.h"
#include "bench/render/video.h"
#include "bench/runner/simulation.h"

namespace eodbench {

// What a picture of a run says it is.
struct RunLabels {
  std::string scenario;    // e.g. "exp3"
  std::string controller;  // e.g. "abftsmc"
};

// Where the frames of a run go: PNG files, a video, or both.
struct FrameOutputs {
  std::optional<std::filesystem::path> folder = std::nullopt;  // frame_00000.png ..., off-thread
  VideoStream* video = nullptr;  // also streamed here, in order (not owned)
};

// Moves frame_00000.png ... frame_(count - 1).png from `staging` into `folder`, a rename each,
// then removes from `folder` the frames of an earlier, longer render: what render --out does
// once every frame has been drawn into a staging folder, so that an interrupted render leaves
// `folder` as it was instead of a set with holes.
void MoveFramesInto(const std::filesystem::path& staging, const std::filesystem::path& folder,
                    size_t count);

// The frames of a recorded run at FrameTimes(trace end, fps), each the row nearest that
// instant: the arm at q with a ghost at qd and a caption (scenario, controller, t). In the
// folder they are frame_00000.png ...; frame files there numbered past this run's last (from
// an earlier, longer render) are removed, so the folder holds exactly this run. The video
// gets every frame; the caller Finishes it. Returns the number of frames.
// @throws std::runtime_error if a file cannot be written or ffmpeg fails.
size_t WriteRunFrames(ArmRenderer& renderer, const Trace& trace, const RunLabels& labels,
                      double fps, const FrameOutputs& outputs);

// Fig. 19: the arm at the rows nearest `times` (s, increasing, non-empty) in one image, the
// end effector's path between the first and last of them, its reference path (dashed) with a
// dot at each instant, and a ghost at the last instant's reference. The caption also says how
// far the end effector is from where its reference puts it at the last instant
// (ToolOffsetText), which is what tells sequences of controllers that move alike apart.
Image RunSequence(ArmRenderer& renderer, const Trace& trace, const RunLabels& labels,
                  std::span<const double> times);

// "<d> mm at <t> s": the distance between the end effector at row `row`'s q and at its qd (mm,
// one decimal), and the row's time (s, two decimals).
std::string ToolOffsetText(ArmRenderer& renderer, const Trace& trace, size_t row);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_RUN_PICTURES_H_
