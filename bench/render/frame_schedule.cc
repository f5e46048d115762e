#include "bench/render/frame_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace eodbench {

std::vector<double> FrameTimes(double t_end, double fps) {
  if (!(fps > 0) || !(t_end >= 0) || !std::isfinite(t_end) || !std::isfinite(fps)) {
    throw std::invalid_argument("FrameTimes: expected fps > 0 and t_end >= 0");
  }
  // A tolerance of 1e-9 frames keeps t_end = 20 s at 30 fps from losing its last grid frame
  // to rounding (20 * 30 = 600.0000000000001 or 599.9999999999999).
  const double frames = t_end * fps;
  const long long last = static_cast<long long>(std::floor(frames + 1e-9));
  std::vector<double> times;
  times.reserve(static_cast<size_t>(last) + 2);
  for (long long k = 0; k <= last; ++k) times.push_back(std::min(t_end, k / fps));
  if (frames - static_cast<double>(last) > 1e-9) times.push_back(t_end);
  return times;
}

size_t NearestRow(const Trace& trace, double t) {
  const auto it = std::lower_bound(trace.t.begin(), trace.t.end(), t);
  if (it == trace.t.begin()) return 0;
  if (it == trace.t.end()) return trace.rows() - 1;
  const size_t after = static_cast<size_t>(it - trace.t.begin());
  return (*it - t) < (t - trace.t[after - 1]) ? after : after - 1;
}

bool IsFrameFileName(std::string_view name) {
  constexpr std::string_view kPrefix = "frame_", kSuffix = ".png";
  if (name.size() < kPrefix.size() + 5 + kSuffix.size() || !name.starts_with(kPrefix) ||
      !name.ends_with(kSuffix)) {
    return false;
  }
  const std::string_view digits =
      name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string FrameFileName(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, kFramePattern, static_cast<int>(index));
  return name;
}

}  // namespace eodbench
