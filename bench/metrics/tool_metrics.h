#ifndef EODBENCH_BENCH_METRICS_TOOL_METRICS_H_
#define EODBENCH_BENCH_METRICS_TOOL_METRICS_H_

// Figures of merit at the gripper: one value per run, not per joint (bench/metrics/README.md,
// "At the tool"). Pure functions of sampled signals, like metrics.h.
//
// With p(q) the tool position of tool_kinematics.h, per sample i the tool's error vector and
// distance are
//   d_i = p(qd_i) − p(q_i),   e_tool,i = |d_i|                                     [mm]
// (q the true joint angles, as for the joint metrics). Then
//   tool_rmse        = sqrt( ∫ e_tool² dt / (t_{n-1} − t_0) )                      [mm]
//   tool_steady_rmse = sqrt( ∫ e_tool² dt / length ) over the steady intervals: the sample
//     intervals [t_{i-1}, t_i] that lie, for every joint, inside one steady window of that
//     joint's segments (metrics.h), so where all three joints are past their transients;
//     nullopt if they have no length                                               [mm]
//   tool_limit_cycle = the largest, over the tool's segments, of the diameter
//     max_{j,k} |d_j − d_k| over the samples of the segment's last cycle_window (2 s; the
//     whole segment if shorter)                                                   [mm]
//     The tool's segments start at sample 0 and wherever any joint's segment starts (its
//     reference jumps), so each lies inside one segment of every joint.
// The diameter, not the largest per-axis range: it does not depend on how the world's axes
// are turned, and it is the largest distance the tip travels between two instants, which is
// what must fit inside the gripper's jaw clearance (the per-axis range can be up to √3
// smaller for the same motion).

#include <array>
#include <optional>
#include <span>

#include "bench/metrics/metrics.h"
#include "bench/metrics/tool_kinematics.h"

namespace eodbench {

struct ToolMetrics {
  double rmse = 0.0;                  // mm, whole run
  std::optional<double> steady_rmse;  // mm; nullopt: no steady interval shared by the joints
  double limit_cycle = 0.0;           // mm, the largest segment's diameter
};

// The joint angles of one sample per joint: qd[j][i], q[j][i] (deg) for joint j + 1.
struct ToolTrace {
  std::span<const double> t;                  // s
  std::array<std::span<const double>, 3> qd;  // deg
  std::array<std::span<const double>, 3> q;   // deg, true angles
};

// The tool metrics of `trace`, whose joints' tracking metrics (ComputeTrackingMetrics on the
// same samples, for their segments and steady windows) are `joints`, in joint order.
// @throws std::invalid_argument if the spans differ in size from t, `joints` does not hold
//   three joints whose segments lie inside the samples, or a value is not finite.
ToolMetrics ComputeToolMetrics(const ToolTrace& trace, std::span<const JointMetrics> joints,
                               const SettlingSettings& settings = {}, const ArmGeometry& arm = {});

// The diameter max_{j,k} |a_j − a_k| of a set of points (0 for fewer than two).
double Diameter(std::span<const Point3> points);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_METRICS_TOOL_METRICS_H_
