#include "bench/metrics/tool_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace eodbench {
namespace {

constexpr double kMmPerM = 1000.0;

void RequireTrace(const ToolTrace& trace, std::span<const JointMetrics> joints) {
  const std::size_t n = trace.t.size();
  for (int j = 0; j < 3; ++j) {
    if (trace.qd[j].size() != n || trace.q[j].size() != n) {
      throw std::invalid_argument("joint " + std::to_string(j + 1) + "'s qd or q has " +
                                  "another number of samples than t (" + std::to_string(n) + ")");
    }
  }
  if (n < 2) throw std::invalid_argument("expected at least 2 samples, got " + std::to_string(n));
  if (joints.size() != 3) {
    throw std::invalid_argument("expected the tracking metrics of 3 joints, got " +
                                std::to_string(joints.size()));
  }
  for (const JointMetrics& joint : joints) {
    for (const SegmentMetrics& s : joint.tracking.segments) {
      if (s.first_sample > s.last_sample || s.last_sample >= n) {
        throw std::invalid_argument("joint " + std::to_string(joint.tracking.joint) +
                                    " has a segment outside the " + std::to_string(n) + " samples");
      }
    }
  }
}

// in_window[i] (i ≥ 1): the interval [t_{i-1}, t_i] lies inside one steady window of every
// joint.
std::vector<char> SharedSteadyIntervals(std::size_t n, std::span<const JointMetrics> joints) {
  std::vector<char> shared(n, 1);
  shared[0] = 0;
  for (const JointMetrics& joint : joints) {
    std::vector<char> mine(n, 0);
    for (const SegmentMetrics& s : joint.tracking.segments) {
      for (std::size_t i = s.steady_first + 1; i <= s.last_sample; ++i) mine[i] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) shared[i] = shared[i] && mine[i];
  }
  return shared;
}

// The first samples of the tool's segments: 0 and every joint's segment starts, sorted.
std::vector<std::size_t> ToolSegmentStarts(std::span<const JointMetrics> joints) {
  std::vector<std::size_t> starts = {0};
  for (const JointMetrics& joint : joints) {
    for (const SegmentMetrics& s : joint.tracking.segments) starts.push_back(s.first_sample);
  }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  return starts;
}

}  // namespace

double Diameter(std::span<const Point3> points) {
  if (points.size() < 2) return 0.0;
  // Exact, with pruning: with c the bounding box's centre and R the largest |a − c|, no pair
  // through a point a is longer than |a − c| + R, so the points are tried farthest from c
  // first and the search stops once that bound cannot beat the best pair found.
  Point3 lo = points[0], hi = points[0];
  for (const Point3& a : points) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], a[k]);
      hi[k] = std::max(hi[k], a[k]);
    }
  }
  const Point3 c = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  std::vector<double> radius(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) radius[i] = Distance(points[i], c);
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&radius](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
  const double largest = radius[order[0]];
  double best = 0.0;
  for (const std::size_t i : order) {
    if (radius[i] + largest <= best) break;
    for (const Point3& b : points) best = std::max(best, Distance(points[i], b));
  }
  return best;
}

ToolMetrics ComputeToolMetrics(const ToolTrace& trace, std::span<const JointMetrics> joints,
                               const SettlingSettings& settings, const ArmGeometry& arm) {
  RequireTrace(trace, joints);
  const std::span<const double> t = trace.t;
  const std::size_t n = t.size();
  std::vector<Point3> d(n);  // mm
  std::vector<double> e2(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point3 want = ToolPositionDeg({trace.qd[0][i], trace.qd[1][i], trace.qd[2][i]}, arm);
    const Point3 got = ToolPositionDeg({trace.q[0][i], trace.q[1][i], trace.q[2][i]}, arm);
    for (int k = 0; k < 3; ++k) d[i][k] = (want[k] - got[k]) * kMmPerM;
    e2[i] = d[i][0] * d[i][0] + d[i][1] * d[i][1] + d[i][2] * d[i][2];
    if (!std::isfinite(e2[i])) {
      throw std::invalid_argument("the tool error at sample " + std::to_string(i) +
                                  " is not a finite number");
    }
  }

  ToolMetrics metrics;
  const std::vector<char> steady = SharedSteadyIntervals(n, joints);
  double integral = 0.0, steady_integral = 0.0, steady_length = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = t[i] - t[i - 1];
    const double piece = 0.5 * (e2[i - 1] + e2[i]) * dt;
    integral += piece;
    if (steady[i]) {
      steady_integral += piece;
      steady_length += dt;
    }
  }
  metrics.rmse = std::sqrt(integral / (t[n - 1] - t[0]));
  if (steady_length > 0.0) metrics.steady_rmse = std::sqrt(steady_integral / steady_length);

  const std::vector<std::size_t> starts = ToolSegmentStarts(joints);
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const std::size_t b = starts[s];
    const std::size_t l = s + 1 < starts.size() ? starts[s + 1] - 1 : n - 1;
    const auto from = static_cast<std::size_t>(
        std::lower_bound(t.begin() + b, t.begin() + l + 1, t[l] - settings.cycle_window) -
        t.begin());
    metrics.limit_cycle = std::max(
        metrics.limit_cycle, Diameter(std::span<const Point3>(d).subspan(from, l + 1 - from)));
  }
  return metrics;
}

}  // namespace eodbench
