#ifndef EODBENCH_BENCH_METRICS_METRICS_H_
#define EODBENCH_BENCH_METRICS_METRICS_H_

// The benchmark's figures of merit (SPEC §3), as pure functions of sampled signals: no
// MuJoCo, no I/O. This header is the one place where the metrics are defined.
//
// Notation, per joint: samples i = 0..n-1 at times t_i (s, strictly increasing), reference
// qd_i and true angle q_i (deg), tracking error e_i = qd_i − q_i (deg). Integrals over the
// run use the trapezoidal rule on the samples:
//   ∫ f dt ≈ Σ_{i=1}^{n-1} (f_{i-1} + f_i)/2 · (t_i − t_{i-1}).
//
// Tracking metrics:
//   RMSE = sqrt( (1/(t_{n-1} − t_0)) · ∫ e² dt )                      [deg]
//   IAE  = ∫ |e| dt                                                     [deg·s]
//
// Segments (for the settling figures): a segment starts at sample 0 and at every sample
// i ≥ 1 with |qd_i − qd_{i-1}| > reference_jump (0.5°); it ends at the sample before the
// next start (the last one at sample n-1). For a segment [b, l]:
//   e0   = |e_b|                                                        [deg]
//   band = band_fraction · e0  (2.5 %)                                  [deg]
//   skipped if e0 < min_initial_error (0.5°): there is no step worth settling from.
//   settled from s = min{ j ∈ [b, l] : |e_k| ≤ band for every k ∈ [j, l] },
//   settling time T = t_s − t_b                                         [s]
//   and the segment did not settle (nullopt) if |e_l| > band.
//   max error after band = max_{k ∈ [f, l]} |e_k| with f the first sample of [b, l] at which
//   |e_f| ≤ band (the first entry into the band, not the final settling), nullopt if the
//   error never enters the band. It measures overshoot back out of the band. [deg]
//
// Per joint, over the segments that were not skipped:
//   settling_time = mean of T, or nullopt if any segment did not settle, and also nullopt
//     if every segment was skipped (no settling time can be measured; the counts below
//     tell the two cases apart).
//   max_error_after_settling = max of the segments' max error after band, or nullopt if
//     no segment entered its band.
//
// Control metrics, per joint, from the K control samples k = 0..K-1 at times τ_k with the
// voltage u_k (V) held (zero-order hold) over [τ_k, τ_{k+1}), the last one until t_end:
//   effort = ∫ u² dt = Σ_k u_k² · (τ_{k+1} − τ_k),  τ_K = t_end      [V²·s]
//     (exact for a zero-order hold, which a trapezoid on the samples would not be)
//   saturation_fraction = #{k : |u_k| ≥ voltage_limit − saturation_tolerance} / K   [1]
//   chattering = (1/T) · Σ_{k=1}^{K-1} |u_k − u_{k-1}|,  T = t_end − τ_0            [V/s]
//     (total variation of the command per second of run)

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace eodbench {

// Thresholds of the settling-time definition; the defaults are SPEC §3's.
struct SettlingSettings {
  double reference_jump = 0.5;     // deg, a larger change of qd between samples starts a segment
  double min_initial_error = 0.5;  // deg, segments whose |e| at the start is below are skipped
  double band_fraction = 0.025;    // 1, band half-width as a fraction of e0
};

struct ControlSettings {
  double voltage_limit = 12.0;         // V, the plant's ctrlrange
  double saturation_tolerance = 1e-9;  // V, |u| this close to the limit counts as saturated
};

struct SegmentMetrics {
  std::size_t first_sample = 0;  // index b of the segment's first sample
  std::size_t last_sample = 0;   // index l of its last sample
  double start = 0.0;            // s, t_b
  double end = 0.0;              // s, t_l
  double e0 = 0.0;               // deg, |e_b|
  bool skipped = false;          // e0 < min_initial_error; the optionals below are then empty
  std::optional<double> settling_time;         // s, t_s − t_b; nullopt: did not settle
  std::optional<double> max_error_after_band;  // deg; nullopt: never entered the band
};

struct JointTrackingMetrics {
  int joint = 0;       // 1-based joint number, as in the trace's column names
  double rmse = 0.0;   // deg
  double iae = 0.0;    // deg·s
  std::optional<double> settling_time;             // s, mean over measured segments
  std::optional<double> max_error_after_settling;  // deg
  int measured_segments = 0;   // segments not skipped
  int unsettled_segments = 0;  // measured segments that did not settle
  std::vector<SegmentMetrics> segments;  // every segment, skipped ones included, in time order
};

struct JointControlMetrics {
  double effort = 0.0;               // V²·s
  double saturation_fraction = 0.0;  // 1, in [0, 1]
  double chattering = 0.0;           // V/s
};

// What one joint scored in one run; `control` is absent when no voltages were recorded.
struct JointMetrics {
  JointTrackingMetrics tracking;
  std::optional<JointControlMetrics> control;
};

// The tracking metrics of joint `joint` from t (s), qd and q (deg), one entry per sample.
// @throws std::invalid_argument if the spans differ in size, have fewer than 2 samples,
//   t is not strictly increasing, a value is not finite, or `settings` are out of range
//   (negative thresholds, band_fraction outside [0, 1)); the message names the sample.
JointTrackingMetrics ComputeTrackingMetrics(int joint, std::span<const double> t,
                                            std::span<const double> qd,
                                            std::span<const double> q,
                                            const SettlingSettings& settings = {});

// The control metrics of one joint from its control samples: u[k] (V) applied from t[k]
// (s) until t[k+1], the last until t_end (s). The run lasts T = t_end − t[0].
// @throws std::invalid_argument if the spans differ in size or are empty, t is not strictly
//   increasing, t_end < t.back() or T ≤ 0, a value is not finite, or voltage_limit ≤ 0 or
//   saturation_tolerance < 0.
JointControlMetrics ComputeControlMetrics(std::span<const double> t,
                                          std::span<const double> u, double t_end,
                                          const ControlSettings& settings = {});

}  // namespace eodbench

#endif  // EODBENCH_BENCH_METRICS_METRICS_H_
