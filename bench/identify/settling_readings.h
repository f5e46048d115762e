#ifndef EODBENCH_BENCH_IDENTIFY_SETTLING_READINGS_H_
#define EODBENCH_BENCH_IDENTIFY_SETTLING_READINGS_H_

// Three readings of the paper's settling time, and the largest RMSE that the motor's slew
// limit allows a run with a given settling time: pure functions of sampled signals, no
// simulation (bench/identify/README.md, "Settling readings and the slew cap").
//
// The paper: "the time it takes for the system errors to converge and stabilize within a range
// of 2.5 % with respect to the origin". Per joint, samples i = 0..n-1 at times t_i (s, strictly
// increasing), reference qd_i and angle q_i (deg), error e_i = qd_i − q_i (deg). The whole run
// is one stretch (no cut where the reference jumps) and times are measured from t_0:
//   kStays          band b_i = 0.025 |e_0| (SettlingSettings::band_fraction); settled from
//                   the first sample s with |e_k| ≤ b_k for every k ≥ s; T = t_s − t_0.
//                   The benchmark's reading: on a reference without jumps (exp1) it is
//                   bench/metrics/metrics.h's settling_time exactly, wherever that measures
//                   one (|e_0| ≥ 0.5°).
//   kFirstEntry     the same band; T = t_f − t_0, f the first sample with |e_f| ≤ b_f.
//   kReferenceBand  band b_i = 0.025 |qd_i|, at each instant; T as for kStays.
// No settling time (nullopt): for kStays and kReferenceBand if |e| > b at the last sample, for
// kFirstEntry if |e| never enters the band.
//
// The slew cap, a bound on RMSE over [t_0, t_0 + W] (W = 10 s, the paper's apparent window,
// bench/metrics/README.md) given only the settling time T, not an estimate of it:
//   The motor's no-load speed bounds the joint's, |q̇| ≤ ω0, so the error changes no faster
//   than |ė| = |q̇d − q̇| ≤ ω0 + |q̇d|. A run settled at T under a reading whose band holds to
//   the end (kStays, kReferenceBand) had |e(T)| ≤ b(T); to get there it cannot have been
//   further out before T than the slew lets it recover. So, with τ = t − t_0,
//     cap(τ) = b(T) + ∫_τ^T (ω0 + |q̇d(s)|) ds   for τ < T   (fell at full slew into the band)
//     cap(τ) = b(τ)                             for τ ≥ T   (in the band)
//   bounds |e(τ)|. So does |e_0| + ∫_0^τ (ω0 + |q̇d(s)|) ds, since the error can also have
//   grown from e_0 no faster than that; before T the cap is the smaller of the two. Then
//   RMSE ≤ sqrt( (1/W) ∫_0^W cap(τ)² dτ ). A run reaches the cap only by leaving e_0 at full
//   slew, turning, falling at full slew into the band at T and staying on its edge. A
//   reported RMSE above its cap contradicts the reported settling time under that reading.
//   kFirstEntry constrains nothing after the first entry (the error may leave again at once),
//   so its cap is +∞.
// What the cap leaves out, so that it stays a bound: anything about the controller. What it
// assumes: |q̇| ≤ ω0. A load pulling along the motion can push the joint past its no-load
// speed by (load − drag) over the back-EMF damping, unless the worm gear self-locks (η ≤ 0.5,
// models/README.md); inside the backlash the link moves freely.

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/report/paper.h"
#include "bench/scenario/scenario.h"

namespace eodbench {

// ω0 at the joint: the motor's 60 rpm no-load speed at 12 V through the 20:1 worm gear
// (models/README.md, "Motors"), 2π/20 rad/s.
inline constexpr double kNoLoadJointSpeed = 18.0;  // deg/s

enum class SettlingReading { kStays, kFirstEntry, kReferenceBand };

inline constexpr std::array<SettlingReading, 3> kSettlingReadings = {
    SettlingReading::kStays, SettlingReading::kFirstEntry, SettlingReading::kReferenceBand};

// "stays", "first_entry", "reference_band".
std::string_view SettlingReadingKey(SettlingReading reading);
// One line, e.g. "last entry into 2.5 % of |e(0)|, in the band to the end of the run".
std::string_view SettlingReadingDescription(SettlingReading reading);

// The settling time (s, from t[0]) of one joint under `reading`, as defined above.
// @throws std::invalid_argument if the spans differ in size or are empty, t is not strictly
//   increasing, or a value is not finite.
std::optional<double> SettlingUnder(SettlingReading reading, std::span<const double> t,
                                    std::span<const double> qd_deg, std::span<const double> q_deg);

// The slew cap (deg) on RMSE over the window [t[0], t[0] + window_s] of a joint whose error
// starts at e0_deg (deg, used by kStays' band) and settled `settling_time` (s, from t[0]) into
// the band of `reading`, tracking the reference qd_deg sampled at t; slew_deg_s is ω0.
// +∞ for kFirstEntry. On the grid, as ComputeTrackingMetrics' rmse_10s: the window ends at
// the last sample t_w ≤ t[0] + window_s and W = t_w − t[0]. |q̇d| is the finite difference
// held over each interval, so ∫|q̇d| ds over [t_{i−1}, t_i] is |qd_i − qd_{i−1}|; T is made a
// node (qd linearly interpolated there); each limit is then linear on each interval, the
// interval is split where the two cross, and cap² is integrated exactly on each piece.
// @throws std::invalid_argument if the spans differ in size or have fewer than 2 samples, t is
//   not strictly increasing, a value is not finite, settling_time is negative or after t's
//   last sample, or slew_deg_s or window_s is not > 0.
double SlewRmseCap(SettlingReading reading, double settling_time, std::span<const double> t,
                   std::span<const double> qd_deg, double e0_deg, double slew_deg_s,
                   double window_s = 10.0);

// One cell of the paper's exp1 (Tables 4-5): its RMSE against the slew cap that its settling
// time implies under one reading.
struct SettlingCapCell {
  SettlingReading reading = SettlingReading::kStays;
  std::string controller;                // of kPaperControllers
  int joint = 1;                         // 1-based
  std::optional<double> paper_settling;  // s, Table 4; none: the paper's dash
  double paper_rmse = 0.0;               // deg, Table 5
  double cap = 0.0;                      // deg, SlewRmseCap; +∞: nothing to bound it with
  bool infeasible = false;               // paper_rmse > cap
};

// Every cell of the paper's exp1, for each reading (in kSettlingReadings order), controller
// (kPaperControllers order) and joint, with the cap from the paper's settling time, exp1's
// reference sampled as the runner does (t_k = k · timestep, k = 0..PhysicsSteps()) and the
// initial error e0 = qd(0) − initial_pose. A dash (never settled) bounds nothing: cap +∞.
// Only the scenario's reference, timestep, duration and initial pose are read: the ideal
// scenarios/exp1.json and the real-arm one give the same cells.
// @throws std::invalid_argument if `paper` has no "exp1", or the scenario's reference jumps
//   by more than SettlingSettings::reference_jump between samples (the paper's settling time
//   would then be a mean over segments, which the cap does not model).
std::vector<SettlingCapCell> InfeasibleCells(const PaperTables& paper, const Scenario& exp1,
                                             double slew_deg_s = kNoLoadJointSpeed);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IDENTIFY_SETTLING_READINGS_H_
