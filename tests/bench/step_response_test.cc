// The stepinfo figures of metrics.h (overshoot, rise time 10–90 %, peak time) on sampled
// second-order step responses, against their closed forms (overshoot e^(−πζ/√(1−ζ²)), peak
// time π/ω_d) and, for the rise time, the analytic response's crossings found by bisection.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "bench/metrics/metric_table.h"
#include "bench/metrics/metrics.h"

namespace eodbench {
namespace {

// The unit step response of ω²/(s² + 2ζω s + ω²), 0 < ζ < 1.
double SecondOrder(double zeta, double omega, double t) {
  const double root = std::sqrt(1 - zeta * zeta);
  return 1 - std::exp(-zeta * omega * t) / root * std::sin(omega * root * t + std::acos(zeta));
}

// The first time y reaches `level` on [0, hi], y increasing there (bisection to 1e-13 s).
double Crossing(const std::function<double(double)>& y, double level, double hi) {
  double lo = 0.0;
  while (hi - lo > 1e-13) {
    const double mid = (lo + hi) / 2;
    (y(mid) < level ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

struct Expected {
  double overshoot, peak_time, rise_time;
};

Expected Analytic(double zeta, double omega) {
  const double root = std::sqrt(1 - zeta * zeta);
  const double peak = std::numbers::pi / (omega * root);
  const auto y = [=](double t) { return SecondOrder(zeta, omega, t); };
  return {100 * std::exp(-std::numbers::pi * zeta / root), peak,
          Crossing(y, 0.9, peak) - Crossing(y, 0.1, peak)};
}

constexpr double kDt = 0.001;

// Two steps of joint 1: 0 → 20° at t = 0 with (ζ, ω) = (0.5, 10 rad/s), then 20 → 5° at t = 3 s
// with (0.7, 6 rad/s); each segment a sampled second-order response from where the last left.
TEST(StepResponse, SecondOrderStepsGiveTheirOvershootRiseAndPeakTimes) {
  std::vector<double> t, qd, q;
  for (int i = 0; i <= 6000; ++i) {
    const double ti = i * kDt;
    t.push_back(ti);
    if (i < 3000) {
      qd.push_back(20);
      q.push_back(20 * SecondOrder(0.5, 10, ti));
    } else {
      const double start = 20 * SecondOrder(0.5, 10, 3.0);
      qd.push_back(5);
      q.push_back(start + (5 - start) * SecondOrder(0.7, 6, ti - 3.0));
    }
  }
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, q);
  ASSERT_EQ(m.segments.size(), 2u);
  const Expected first = Analytic(0.5, 10), second = Analytic(0.7, 6);
  EXPECT_NEAR(first.overshoot, 16.3033, 1e-4);  // the textbook value for ζ = 0.5
  for (int s = 0; s < 2; ++s) {
    const SegmentMetrics& segment = m.segments[s];
    const Expected& want = s == 0 ? first : second;
    ASSERT_FALSE(segment.skipped);
    ASSERT_TRUE(segment.overshoot && segment.peak_time && segment.rise_time) << s;
    // The sampled peak is within half a sample of the true one: y' = 0 there, so the
    // overshoot is off by O(dt²) and the peak time by at most dt/2.
    EXPECT_NEAR(*segment.overshoot, want.overshoot, 1e-2) << s;
    EXPECT_NEAR(*segment.peak_time, want.peak_time, kDt / 2 + 1e-12) << s;
    // Linear interpolation between samples: off by O(dt²).
    EXPECT_NEAR(*segment.rise_time, want.rise_time, 1e-5) << s;
  }
  // Per joint: the worst overshoot, the mean rise and peak times.
  EXPECT_EQ(m.overshoot, std::max(*m.segments[0].overshoot, *m.segments[1].overshoot));
  EXPECT_NEAR(*m.overshoot, first.overshoot, 1e-2);
  EXPECT_NEAR(*m.rise_time, (first.rise_time + second.rise_time) / 2, 1e-5);
  EXPECT_NEAR(*m.peak_time, (first.peak_time + second.peak_time) / 2, kDt / 2 + 1e-12);
  // The metric table reads them.
  JointMetrics joint;
  joint.tracking = m;
  EXPECT_EQ(MetricValue(Metric::kOvershoot, joint), m.overshoot);
  EXPECT_EQ(MetricValue(Metric::kRiseTime, joint), m.rise_time);
  EXPECT_EQ(MetricValue(Metric::kPeakTime, joint), m.peak_time);
}

// A first-order approach that gets only 80 % of the way: no overshoot, no rise time (it never
// reaches 90 %), the peak at the last sample (the progress keeps growing).
TEST(StepResponse, AResponseThatNeverReaches90PercentHasNoRiseTime) {
  std::vector<double> t, qd, q;
  for (int i = 0; i <= 2000; ++i) {
    t.push_back(i * kDt);
    qd.push_back(-10);
    q.push_back(-8 * (1 - std::exp(-i * kDt / 0.1)));  // a downward step of 10°
  }
  const JointTrackingMetrics m = ComputeTrackingMetrics(2, t, qd, q);
  ASSERT_EQ(m.measured_segments, 1);
  EXPECT_EQ(m.overshoot, 0.0);
  EXPECT_FALSE(m.rise_time.has_value());
  EXPECT_FALSE(m.segments[0].rise_time.has_value());
  ASSERT_TRUE(m.peak_time.has_value());
  EXPECT_DOUBLE_EQ(*m.peak_time, 2.0);
}

// No step worth measuring (|e0| < 0.5°): every stepinfo figure is none.
TEST(StepResponse, SkippedSegmentsHaveNoStepFigures) {
  const std::vector<double> t = {0, 1, 2}, qd = {1, 1, 1}, q = {0.9, 1.0, 1.0};
  const JointTrackingMetrics m = ComputeTrackingMetrics(3, t, qd, q);
  ASSERT_TRUE(m.segments[0].skipped);
  EXPECT_FALSE(m.overshoot || m.rise_time || m.peak_time);
  EXPECT_FALSE(m.segments[0].overshoot || m.segments[0].rise_time || m.segments[0].peak_time);
}

}  // namespace
}  // namespace eodbench
