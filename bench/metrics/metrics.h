#ifndef EODBENCH_BENCH_METRICS_METRICS_H_
#define EODBENCH_BENCH_METRICS_METRICS_H_

// The benchmark's figures of merit, as pure functions of sampled signals: no MuJoCo, no I/O.
// This header is the one place where the metrics are defined (bench/metrics/README.md
// explains them with examples).
//
// Notation, per joint: samples i = 0..n-1 at times t_i (s, strictly increasing), reference
// qd_i and true angle q_i (deg), tracking error e_i = qd_i − q_i (deg). Integrals over the
// run use the trapezoidal rule on the samples:
//   ∫ f dt ≈ Σ_{i=1}^{n-1} (f_{i-1} + f_i)/2 · (t_i − t_{i-1}).
//
// Tracking metrics:
//   RMSE = sqrt( (1/(t_{n-1} − t_0)) · ∫ e² dt )                      [deg]
//   IAE  = ∫ |e| dt                                                     [deg·s]
//   (both per the paper's eq. (49), over the whole run)
//
// The paper's apparent window (an inference: reports/README.md gives the evidence). Its IAE
// column equals √10 × its RMSE column, which is what √(∫ e² dt) gives when RMSE is taken over
// a 10 s window. So, over the samples with t_i ≤ t_0 + paper_window (10 s; the whole run if
// it is shorter), with W = t_w − t_0 the window's length (t_w its last sample):
//   rmse_10s  = sqrt( (1/W) · ∫_window e² dt )                          [deg]
//   iae_paper = sqrt( ∫_window e² dt )                                  [deg·s^(1/2)]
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
// What comes after the transient (every segment, skipped ones included):
//   steady window = [w, l] with w = the settling sample s if the segment settled; the sample
//     at or after t_b + steady_delay (2 s) if it did not; b if it was skipped (no transient
//     to wait out). Empty if w falls after l or the window has no length.
//   steady RMSE   = sqrt( ∫_{t_w}^{t_l} e² dt / (t_l − t_w) ), nullopt if the window is empty [deg]
//   limit cycle   = max e_k − min e_k (signed error, peak to peak) over the samples k of
//     [b, l] with t_k ≥ t_l − cycle_window (2 s; the whole segment if it is shorter) [deg]
//
// Step response (stepinfo), per segment that is not skipped, on the progress
//   y_k = 1 − e_k / e_b   (0 at the segment's start, 1 on the reference; for a constant
//                          reference y_k = (q_k − q_b) / (qd − q_b), the step's fraction done)
//   overshoot = 100 · max(0, max_k y_k − 1)                             [%] of the step e0
//   peak time = t_p − t_b, p the first sample of [b, l] where y is largest  [s]
//   rise time = t(0.9) − t(0.1), t(c) the first time y reaches c, linearly interpolated
//     between the samples on either side; nullopt if y never reaches 0.9 [s]
//
// Per joint, over the segments that were not skipped:
//   settling_time = mean of T, or nullopt if any segment did not settle, and also nullopt
//     if every segment was skipped (no settling time can be measured; the counts below
//     tell the two cases apart).
//   max_error_after_settling = max of the segments' max error after band, or nullopt if
//     no segment entered its band.
//   overshoot = the worst (largest) segment's; rise_time = mean of the rise times, nullopt
//     if a segment never reached 90 %; peak_time = mean of the peak times. All three are
//     nullopt if every segment was skipped.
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

// Thresholds of the definitions above, with the benchmark's defaults.
struct SettlingSettings {
  double reference_jump = 0.5;     // deg, a larger change of qd between samples starts a segment
  double min_initial_error = 0.5;  // deg, segments whose |e| at the start is below are skipped
  double band_fraction = 0.025;    // 1, band half-width as a fraction of e0
  double steady_delay = 2.0;       // s, where the steady window starts if a segment never settles
  double cycle_window = 2.0;       // s, the limit cycle is measured over each segment's last 2 s
  double paper_window = 10.0;      // s, rmse_10s and iae_paper integrate over [t_0, t_0 + 10]
};

struct DisturbanceSettings {
  double recovery_band = 0.25;  // deg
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
  std::optional<double> steady_rmse;           // deg; nullopt: empty steady window
  double limit_cycle = 0.0;                    // deg, peak to peak over the last 2 s
  // Index w of the steady window's first sample: the window is [w, l], empty if w >= l.
  std::size_t steady_first = 0;
  std::optional<double> overshoot;  // %, of e0; nullopt: skipped
  std::optional<double> rise_time;  // s, 10 % to 90 %; nullopt: skipped or never reached 90 %
  std::optional<double> peak_time;  // s after t_b; nullopt: skipped
};

struct JointTrackingMetrics {
  int joint = 0;                        // 1-based joint number, as in the trace's column names
  double rmse = 0.0;                    // deg, whole run
  double iae = 0.0;                     // deg·s, whole run
  double rmse_10s = 0.0;                // deg, over the paper's apparent window
  double iae_paper = 0.0;               // deg·s^(1/2), sqrt(∫ e² dt) over that window
  std::optional<double> settling_time;  // s, mean over measured segments
  std::optional<double> max_error_after_settling;  // deg
  std::optional<double> steady_rmse;               // deg; nullopt: no steady window anywhere
  double limit_cycle = 0.0;                        // deg, the largest segment's
  std::optional<double> overshoot;                 // %, the worst measured segment's
  std::optional<double> rise_time;                 // s, mean over measured segments
  std::optional<double> peak_time;                 // s, mean over measured segments
  int measured_segments = 0;                       // segments not skipped
  int unsettled_segments = 0;                      // measured segments that did not settle
  std::vector<SegmentMetrics> segments;  // every segment, skipped ones included, in time order
};

struct JointControlMetrics {
  double effort = 0.0;               // V²·s
  double saturation_fraction = 0.0;  // 1, in [0, 1]
  double chattering = 0.0;           // V/s
};

// A torque pulse on one joint, as the disturbance metrics need it.
struct Pulse {
  int joint = 0;          // 1-based
  double start = 0.0;     // s
  double duration = 0.0;  // s
};

// One pulse's response, on the error of the joint it hit.
struct DisturbanceMetrics {
  int joint = 0;                        // 1-based
  double start = 0.0;                   // s, the pulse's start
  double end = 0.0;                     // s, the pulse's end
  double window_end = 0.0;              // s, z: the next pulse's start or the run's end
  double peak_deviation = 0.0;          // deg
  std::optional<double> recovery_time;  // s after the pulse's end; nullopt: never recovered
};

// What one joint scored in one run; `control` is absent when no voltages were recorded.
struct JointMetrics {
  JointTrackingMetrics tracking;
  std::optional<JointControlMetrics> control;
  std::vector<DisturbanceMetrics> disturbances;  // the pulses that hit this joint, in time order
};

// The tracking metrics of joint `joint` from t (s), qd and q (deg), one entry per sample.
// @throws std::invalid_argument if the spans differ in size, have fewer than 2 samples,
//   t is not strictly increasing, a value is not finite, or `settings` are out of range
//   (negative thresholds, band_fraction outside [0, 1)); the message names the sample.
JointTrackingMetrics ComputeTrackingMetrics(int joint, std::span<const double> t,
                                            std::span<const double> qd, std::span<const double> q,
                                            const SettlingSettings& settings = {});

// The response of joint `joint`'s error to each pulse of `pulses` (every joint's pulses,
// sorted by start) that hits it, on the samples of ComputeTrackingMetrics.
// @throws std::invalid_argument on the same bad input as ComputeTrackingMetrics, a pulse
//   with a negative or non-finite time or duration, or pulses not sorted by start.
std::vector<DisturbanceMetrics> ComputeDisturbanceMetrics(int joint, std::span<const double> t,
                                                          std::span<const double> qd,
                                                          std::span<const double> q,
                                                          std::span<const Pulse> pulses,
                                                          const DisturbanceSettings& settings = {});

// The control metrics of one joint from its control samples: u[k] (V) applied from t[k]
// (s) until t[k+1], the last until t_end (s). The run lasts T = t_end − t[0].
// @throws std::invalid_argument if the spans differ in size or are empty, t is not strictly
//   increasing, t_end < t.back() or T ≤ 0, a value is not finite, or voltage_limit ≤ 0 or
//   saturation_tolerance < 0.
JointControlMetrics ComputeControlMetrics(std::span<const double> t, std::span<const double> u,
                                          double t_end, const ControlSettings& settings = {});

}  // namespace eodbench

#endif  // EODBENCH_BENCH_METRICS_METRICS_H_
