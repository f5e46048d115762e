#include "bench/render/run_pictures.h"

#include <charconv>
#include <cstdio>
#include <optional>
#include <regex>
#include <stdexcept>
#include <vector>

#include "bench/io/format.h"
#include "bench/render/frame_schedule.h"
#include "bench/render/png_queue.h"

namespace eodbench {
namespace {

std::string Fixed(double value) { return FormatFixed(value, 2); }

Caption RunCaption(const RunLabels& labels, const std::string& t, const std::string& legend) {
  return Caption{{{"scenario", labels.scenario}, {"controller", labels.controller}, {"t", t}},
                 legend};
}

void RemoveFramesFrom(const std::filesystem::path& out, size_t first_stale) {
  const std::regex frame_name(R"(frame_(\d{5,})\.png)");
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, match, frame_name)) continue;
    // A number too large for size_t (frame_99999999999999999999.png) is past every frame too.
    const std::string digits = match[1].str();
    size_t index = 0;
    const bool fits =
        std::from_chars(digits.data(), digits.data() + digits.size(), index).ec == std::errc();
    if (!fits || index >= first_stale) std::filesystem::remove(entry.path());
  }
}

}  // namespace

void MoveFramesInto(const std::filesystem::path& staging, const std::filesystem::path& folder,
                    size_t count) {
  for (size_t i = 0; i < count; ++i) {
    std::filesystem::rename(staging / FrameFileName(i), folder / FrameFileName(i));
  }
  RemoveFramesFrom(folder, count);
}

size_t WriteRunFrames(ArmRenderer& renderer, const Trace& trace, const RunLabels& labels,
                      double fps, const FrameOutputs& outputs) {
  if (trace.rows() == 0) throw std::invalid_argument("WriteRunFrames: empty trace");
  const std::vector<double> times = FrameTimes(trace.t.back(), fps);
  std::optional<PngQueue> pngs;  // frame i+1 is drawn while frame i is encoded and written
  if (outputs.folder) {
    std::filesystem::create_directories(*outputs.folder);
    pngs.emplace();
  }
  for (size_t i = 0; i < times.size(); ++i) {
    const size_t row = NearestRow(trace, times[i]);
    const Caption caption =
        RunCaption(labels, Fixed(trace.t[row]) + " s", "green ghost: reference");
    Image image = renderer.RenderFrame(trace.q[row], trace.qd[row], caption);
    if (outputs.video != nullptr) {
      outputs.video->Push(pngs ? image : std::move(image));  // a copy only if the PNGs need it
    }
    if (pngs) pngs->Push(*outputs.folder / FrameFileName(i), std::move(image));
  }
  if (pngs) {
    pngs->Finish();
    RemoveFramesFrom(*outputs.folder, times.size());
  }
  return times.size();
}

Image RunSequence(ArmRenderer& renderer, const Trace& trace, const RunLabels& labels,
                  std::span<const double> times) {
  if (trace.rows() == 0 || times.empty()) {
    throw std::invalid_argument("RunSequence: empty trace or no times");
  }
  std::vector<size_t> rows;
  for (double t : times) rows.push_back(NearestRow(trace, t));
  PoseSequence sequence;
  std::string list;
  for (size_t row : rows) {
    sequence.poses.push_back(trace.q[row]);
    sequence.reference_marks.push_back(trace.qd[row]);
    list += (list.empty() ? "" : ", ") + Fixed(trace.t[row]);
  }
  for (size_t row = rows.front(); row <= rows.back(); ++row) {
    sequence.path.push_back(trace.q[row]);
    sequence.reference_path.push_back(trace.qd[row]);
  }
  sequence.reference_pose = trace.qd[rows.back()];
  Caption caption = RunCaption(
      labels, list + " s",
      rows.size() == 1 ? "green ghost: the reference pose"
                       : "green: end effector path; blue: its reference (dots at the instants)");
  caption.lines.emplace_back("tool off ref.", ToolOffsetText(renderer, trace, rows.back()));
  return renderer.RenderSequence(sequence, caption);
}

std::string ToolOffsetText(ArmRenderer& renderer, const Trace& trace, size_t row) {
  const Vec3 offset = renderer.EndEffector(trace.q[row]) - renderer.EndEffector(trace.qd[row]);
  return FormatFixed(1000.0 * offset.norm(), 1) + " mm at " + Fixed(trace.t[row]) + " s";
}

}  // namespace eodbench
