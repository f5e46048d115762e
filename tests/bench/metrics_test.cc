#include "bench/metrics/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/metrics/metric_table.h"
#include "bench/metrics/metrics_json.h"

namespace eodbench {
namespace {

// Times k·dt for k = 0..n-1; dt a power of two keeps them exact.
std::vector<double> Times(std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * dt;
  return t;
}

// q = qd − e, so that the error the metrics see is e again (exactly when qd = 0).
std::vector<double> AngleFromError(const std::vector<double>& qd, const std::vector<double>& e) {
  std::vector<double> q(qd.size());
  for (std::size_t k = 0; k < qd.size(); ++k) q[k] = qd[k] - e[k];
  return q;
}

std::string ThrownMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

// e(t) = E0·e^(−t/τ) on a zero reference over T = 5 s, with a fine step.
struct ExponentialDecay {
  static constexpr double kE0 = 10.0;                    // deg
  static constexpr double kTau = 0.5;                    // s
  static constexpr double kDt = 1.0 / 8192.0;            // s
  static constexpr std::size_t kSamples = 5 * 8192 + 1;  // T = 5 s
  std::vector<double> t = Times(kSamples, kDt);
  std::vector<double> qd = std::vector<double>(kSamples, 0.0);
  std::vector<double> e = [this] {
    std::vector<double> v(kSamples);
    for (std::size_t k = 0; k < kSamples; ++k) v[k] = kE0 * std::exp(-t[k] / kTau);
    return v;
  }();
};

TEST(MetricsTest, ExponentialDecayMatchesClosedForms) {
  const ExponentialDecay signal;
  const double T = signal.t.back();
  const double tau = ExponentialDecay::kTau;
  const double e0 = ExponentialDecay::kE0;
  const JointTrackingMetrics m =
      ComputeTrackingMetrics(2, signal.t, signal.qd, AngleFromError(signal.qd, signal.e));

  EXPECT_EQ(m.joint, 2);
  const double iae = e0 * tau * (1.0 - std::exp(-T / tau));
  const double rmse = e0 * std::sqrt(tau * (1.0 - std::exp(-2.0 * T / tau)) / (2.0 * T));
  // Trapezoid error ~ dt²/(12τ²) relative: ~1e-8 here.
  EXPECT_NEAR(m.iae, iae, 1e-7 * iae);
  EXPECT_NEAR(m.rmse, rmse, 1e-7 * rmse);

  ASSERT_EQ(m.segments.size(), 1u);
  EXPECT_EQ(m.measured_segments, 1);
  EXPECT_EQ(m.unsettled_segments, 0);
  const double settling = tau * std::log(40.0);
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_GE(*m.settling_time, settling);
  EXPECT_LE(*m.settling_time, settling + ExponentialDecay::kDt);
  ASSERT_TRUE(m.segments[0].settling_time.has_value());
  EXPECT_EQ(*m.segments[0].settling_time, *m.settling_time);
  EXPECT_EQ(m.segments[0].e0, e0);
  // A monotone decay never leaves the band: the largest error inside it is the one at entry.
  ASSERT_TRUE(m.max_error_after_settling.has_value());
  EXPECT_LE(*m.max_error_after_settling, 0.025 * e0);
  EXPECT_GE(*m.max_error_after_settling, 0.025 * e0 * std::exp(-ExponentialDecay::kDt / tau));
}

TEST(MetricsTest, NegativeErrorsGiveTheSameMetrics) {
  const ExponentialDecay signal;
  std::vector<double> negative(signal.e.size());
  for (std::size_t k = 0; k < negative.size(); ++k) negative[k] = -signal.e[k];
  const JointTrackingMetrics pos =
      ComputeTrackingMetrics(1, signal.t, signal.qd, AngleFromError(signal.qd, signal.e));
  const JointTrackingMetrics neg =
      ComputeTrackingMetrics(1, signal.t, signal.qd, AngleFromError(signal.qd, negative));
  EXPECT_EQ(neg.rmse, pos.rmse);
  EXPECT_EQ(neg.iae, pos.iae);
  EXPECT_EQ(neg.settling_time, pos.settling_time);
  EXPECT_EQ(neg.max_error_after_settling, pos.max_error_after_settling);
  EXPECT_EQ(neg.segments[0].e0, ExponentialDecay::kE0);
}

TEST(MetricsTest, ConstantErrorIntegratesExactly) {
  const std::vector<double> t = {0.0, 0.5, 1.0, 3.0};
  const std::vector<double> qd = {100.0, 100.0, 100.0, 100.0};
  const std::vector<double> q = {98.0, 98.0, 98.0, 98.0};
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, q);
  EXPECT_DOUBLE_EQ(m.rmse, 2.0);
  EXPECT_DOUBLE_EQ(m.iae, 6.0);
  // Never inside a 0.05° band around a 2° error.
  EXPECT_FALSE(m.settling_time.has_value());
  EXPECT_FALSE(m.max_error_after_settling.has_value());
  ASSERT_EQ(m.segments.size(), 1u);
  EXPECT_FALSE(m.segments[0].settling_time.has_value());
  EXPECT_FALSE(m.segments[0].max_error_after_band.has_value());
  EXPECT_EQ(m.unsettled_segments, 1);
}

TEST(MetricsTest, TrapezoidOnTheSquaredError) {
  // e = 0, 2, 2 over dt = 1, 1: ∫e² = (0+4)/2 + (4+4)/2 = 6, ∫|e| = 1 + 2 = 3.
  const std::vector<double> t = {0.0, 1.0, 2.0};
  const std::vector<double> qd = {0.0, 0.0, 0.0};
  const std::vector<double> q = {0.0, -2.0, -2.0};
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, q);
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(m.iae, 3.0);
}

// Three steps of the reference, dt = 0.25 s; errors chosen so each segment's figures can be
// read off by hand.
struct ThreeSteps {
  std::vector<double> t = Times(12, 0.25);
  std::vector<double> qd = {0, 0, 0, 0, 10, 10, 10, 10, 4, 4, 4, 4};
  std::vector<double> e = {
      2,  1,   0.04, 0.03,  // e0 = 2, band 0.05: enters and stays at k = 2
      -8, 0.1, 0.3,  0.1,   // e0 = 8, band 0.2: enters at 5, leaves at 6, back at 7
      6,  3,   0.1,  0,     // e0 = 6, band 0.15: enters and stays at k = 10
  };
};

TEST(MetricsTest, PiecewiseStepsMakeOneSegmentEach) {
  const ThreeSteps s;
  const JointTrackingMetrics m = ComputeTrackingMetrics(3, s.t, s.qd, AngleFromError(s.qd, s.e));
  ASSERT_EQ(m.segments.size(), 3u);
  EXPECT_EQ(m.measured_segments, 3);
  EXPECT_EQ(m.unsettled_segments, 0);

  const double starts[] = {0.0, 1.0, 2.0};
  const double ends[] = {0.75, 1.75, 2.75};
  const double e0[] = {2.0, 8.0, 6.0};
  const double settling[] = {0.5, 0.75, 0.5};
  const double max_after_band[] = {0.04, 0.3, 0.1};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("segment " + std::to_string(i));
    const SegmentMetrics& seg = m.segments[i];
    EXPECT_EQ(seg.first_sample, 4u * i);
    EXPECT_EQ(seg.last_sample, 4u * i + 3);
    EXPECT_EQ(seg.start, starts[i]);
    EXPECT_EQ(seg.end, ends[i]);
    EXPECT_DOUBLE_EQ(seg.e0, e0[i]);
    EXPECT_FALSE(seg.skipped);
    ASSERT_TRUE(seg.settling_time.has_value());
    EXPECT_EQ(*seg.settling_time, settling[i]);
    ASSERT_TRUE(seg.max_error_after_band.has_value());
    EXPECT_NEAR(*seg.max_error_after_band, max_after_band[i], 1e-12);
  }
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_DOUBLE_EQ(*m.settling_time, (0.5 + 0.75 + 0.5) / 3.0);
  ASSERT_TRUE(m.max_error_after_settling.has_value());
  EXPECT_NEAR(*m.max_error_after_settling, 0.3, 1e-12);
}

TEST(MetricsTest, UnsettledSegmentMakesTheJointNull) {
  ThreeSteps s;
  s.e[11] = 0.2;  // outside the last segment's 0.15° band at its final sample
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, s.t, s.qd, AngleFromError(s.qd, s.e));
  ASSERT_EQ(m.segments.size(), 3u);
  EXPECT_TRUE(m.segments[0].settling_time.has_value());
  EXPECT_TRUE(m.segments[1].settling_time.has_value());
  EXPECT_FALSE(m.segments[2].settling_time.has_value());
  // It did enter the band (at k = 10), so its overshoot is measured from there.
  ASSERT_TRUE(m.segments[2].max_error_after_band.has_value());
  EXPECT_NEAR(*m.segments[2].max_error_after_band, 0.2, 1e-12);
  EXPECT_FALSE(m.settling_time.has_value());
  EXPECT_EQ(m.measured_segments, 3);
  EXPECT_EQ(m.unsettled_segments, 1);
  EXPECT_NEAR(*m.max_error_after_settling, 0.3, 1e-12);
}

TEST(MetricsTest, SettlingCountsFromTheLastExitNotTheFirstEntry) {
  // band 0.25: inside at k = 1, out at k = 2, inside from k = 3 on.
  const std::vector<double> t = Times(6, 0.5);
  const std::vector<double> qd(6, 0.0);
  const std::vector<double> e = {10, 0.2, 0.9, 0.1, 0.2, 0.24};
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_EQ(*m.settling_time, 1.5);
  EXPECT_EQ(*m.max_error_after_settling, 0.9);
}

TEST(MetricsTest, ReferenceJumpsUpToHalfADegreeDoNotStartASegment) {
  const std::vector<double> t = Times(6, 0.25);
  const std::vector<double> e = {5, 1, 0.1, 0.1, 0.1, 0.1};
  // A ramp of 0.4°/sample and a single jump of exactly 0.5°.
  const std::vector<double> ramp = {10, 10.4, 10.8, 11.2, 11.6, 12.0};
  const std::vector<double> half = {10, 10, 10, 10.5, 10.5, 10.5};
  EXPECT_EQ(ComputeTrackingMetrics(1, t, ramp, AngleFromError(ramp, e)).segments.size(), 1u);
  EXPECT_EQ(ComputeTrackingMetrics(1, t, half, AngleFromError(half, e)).segments.size(), 1u);
  // Just over 0.5° does, downwards too.
  const std::vector<double> down = {10, 10, 10, 9.4, 9.4, 9.4};
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, down, AngleFromError(down, e));
  ASSERT_EQ(m.segments.size(), 2u);
  EXPECT_EQ(m.segments[1].start, 0.75);
  EXPECT_EQ(m.segments[0].end, 0.5);
}

TEST(MetricsTest, SmallInitialErrorIsSkipped) {
  ThreeSteps s;
  s.e[4] = 0.4;  // the second step starts already within 0.5° of its target
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, s.t, s.qd, AngleFromError(s.qd, s.e));
  ASSERT_EQ(m.segments.size(), 3u);
  EXPECT_TRUE(m.segments[1].skipped);
  EXPECT_FALSE(m.segments[1].settling_time.has_value());
  EXPECT_FALSE(m.segments[1].max_error_after_band.has_value());
  EXPECT_NEAR(m.segments[1].e0, 0.4, 1e-12);
  EXPECT_EQ(m.measured_segments, 2);
  // Its 0.3° excursion is not counted either.
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_DOUBLE_EQ(*m.settling_time, 0.5);
  EXPECT_NEAR(*m.max_error_after_settling, 0.1, 1e-12);
}

TEST(MetricsTest, EverySegmentSkippedGivesNull) {
  const std::vector<double> t = Times(4, 0.25);
  const std::vector<double> qd = {0, 0, 5, 5};
  const std::vector<double> e = {0.2, 0.4, 0.49, 0.3};
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  ASSERT_EQ(m.segments.size(), 2u);
  EXPECT_TRUE(m.segments[0].skipped);
  EXPECT_TRUE(m.segments[1].skipped);
  EXPECT_EQ(m.measured_segments, 0);
  EXPECT_EQ(m.unsettled_segments, 0);
  EXPECT_FALSE(m.settling_time.has_value());
  EXPECT_FALSE(m.max_error_after_settling.has_value());
  EXPECT_GT(m.rmse, 0.0);
}

TEST(MetricsTest, SettingsChangeTheThresholds) {
  const ThreeSteps s;
  SettlingSettings wide;
  wide.band_fraction = 0.5;  // bands 1, 4, 3
  const JointTrackingMetrics m =
      ComputeTrackingMetrics(1, s.t, s.qd, AngleFromError(s.qd, s.e), wide);
  EXPECT_EQ(*m.segments[0].settling_time, 0.25);
  EXPECT_EQ(*m.segments[1].settling_time, 0.25);
  EXPECT_EQ(*m.segments[2].settling_time, 0.25);
}

TEST(MetricsTest, TrackingRejectsBadInput) {
  const std::vector<double> t = {0.0, 0.1, 0.2};
  const std::vector<double> x = {1.0, 2.0, 3.0};
  const std::vector<double> two = {1.0, 2.0};
  EXPECT_NE(ThrownMessage([&] { ComputeTrackingMetrics(1, t, x, two); }).find("3 samples"),
            std::string::npos);
  const std::vector<double> one = {0.0};
  EXPECT_NE(ThrownMessage([&] { ComputeTrackingMetrics(1, one, one, one); }).find("at least 2"),
            std::string::npos);
  const std::vector<double> repeated = {0.0, 0.1, 0.1};
  EXPECT_NE(ThrownMessage([&] { ComputeTrackingMetrics(1, repeated, x, x); }).find("t[2]"),
            std::string::npos);
  std::vector<double> nan = x;
  nan[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ThrownMessage([&] { ComputeTrackingMetrics(1, t, x, nan); }).find("q[1]"),
            std::string::npos);
  std::vector<double> inf = x;
  inf[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(ThrownMessage([&] { ComputeTrackingMetrics(1, t, inf, x); }).find("qd[0]"),
            std::string::npos);
  SettlingSettings bad;
  bad.band_fraction = 1.0;
  EXPECT_NE(ThrownMessage([&] { ComputeTrackingMetrics(1, t, x, x, bad); }).find("band_fraction"),
            std::string::npos);
  // Finite inputs whose squares overflow must not come back as inf.
  const std::vector<double> huge = {1e200, 1e200, 1e200};
  EXPECT_NE(ThrownMessage([&] { ComputeTrackingMetrics(1, t, huge, x); }).find("overflow"),
            std::string::npos);
}

TEST(MetricsTest, ControlMetricsOnHandMadeVoltages) {
  const std::vector<double> t = {0.0, 0.25, 0.5, 0.75};
  const std::vector<double> u = {12.0, -12.0, 6.0, 6.0};
  const JointControlMetrics m = ComputeControlMetrics(t, u, 1.25);
  // 144·0.25 + 144·0.25 + 36·0.25 + 36·0.5 (the last held to t_end)
  EXPECT_DOUBLE_EQ(m.effort, 36.0 + 36.0 + 9.0 + 18.0);
  EXPECT_DOUBLE_EQ(m.saturation_fraction, 0.5);
  // (24 + 18 + 0) V over 1.25 s
  EXPECT_DOUBLE_EQ(m.chattering, 42.0 / 1.25);
}

TEST(MetricsTest, EffortIsTheZeroOrderHoldIntegral) {
  // A trapezoid on the samples would give 50 + 100; the hold gives 0·1 + 100·1.
  const std::vector<double> t = {0.0, 1.0};
  const std::vector<double> u = {0.0, 10.0};
  const JointControlMetrics m = ComputeControlMetrics(t, u, 2.0);
  EXPECT_DOUBLE_EQ(m.effort, 100.0);
  EXPECT_DOUBLE_EQ(m.chattering, 5.0);
  EXPECT_EQ(m.saturation_fraction, 0.0);
}

TEST(MetricsTest, SaturationToleranceAndLimit) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> u = {12.0 - 1e-10, -12.0, 12.0 - 1e-6, 0.0, 12.5};
  EXPECT_DOUBLE_EQ(ComputeControlMetrics(t, u, 5.0).saturation_fraction, 3.0 / 5.0);
  ControlSettings six;
  six.voltage_limit = 6.0;
  EXPECT_DOUBLE_EQ(ComputeControlMetrics(t, u, 5.0, six).saturation_fraction, 4.0 / 5.0);
}

TEST(MetricsTest, ConstantVoltageHasNoChattering) {
  const std::vector<double> t = Times(100, 0.01);
  const std::vector<double> u(100, -3.0);
  const JointControlMetrics m = ComputeControlMetrics(t, u, 1.0);
  EXPECT_EQ(m.chattering, 0.0);
  EXPECT_NEAR(m.effort, 9.0, 1e-12);
}

TEST(MetricsTest, ControlRejectsBadInput) {
  const std::vector<double> t = {0.0, 0.1};
  const std::vector<double> u = {1.0, 2.0};
  const std::vector<double> empty;
  EXPECT_THROW(ComputeControlMetrics(empty, empty, 1.0), std::invalid_argument);
  EXPECT_THROW(ComputeControlMetrics(t, std::vector<double>{1.0}, 1.0), std::invalid_argument);
  EXPECT_NE(ThrownMessage([&] { ComputeControlMetrics(t, u, 0.05); }).find("t_end"),
            std::string::npos);
  const std::vector<double> single = {0.0};
  EXPECT_NE(ThrownMessage([&] { ComputeControlMetrics(single, single, 0.0); }).find("duration"),
            std::string::npos);
  const std::vector<double> backwards = {0.1, 0.0};
  EXPECT_THROW(ComputeControlMetrics(backwards, u, 1.0), std::invalid_argument);
  const std::vector<double> nan = {1.0, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(ComputeControlMetrics(t, nan, 1.0), std::invalid_argument);
  ControlSettings bad;
  bad.voltage_limit = 0.0;
  EXPECT_THROW(ComputeControlMetrics(t, u, 1.0, bad), std::invalid_argument);
}

TEST(MetricsJsonTest, OptionalsBecomeNullAndKeysAreComplete) {
  ThreeSteps s;
  s.e[4] = 0.4;   // segment 1 skipped
  s.e[11] = 0.2;  // segment 2 unsettled
  JointMetrics joint;
  joint.tracking = ComputeTrackingMetrics(2, s.t, s.qd, AngleFromError(s.qd, s.e));
  const nlohmann::json j = joint;
  EXPECT_EQ(j.at("joint"), 2);
  EXPECT_EQ(j.at("rmse").get<double>(), joint.tracking.rmse);
  EXPECT_EQ(j.at("iae").get<double>(), joint.tracking.iae);
  EXPECT_TRUE(j.at("settling_time").is_null());
  EXPECT_NEAR(j.at("max_error_after_settling").get<double>(), 0.2, 1e-12);
  EXPECT_EQ(j.at("measured_segments"), 2);
  EXPECT_EQ(j.at("unsettled_segments"), 1);
  EXPECT_TRUE(j.at("effort").is_null());
  EXPECT_TRUE(j.at("saturation_fraction").is_null());
  EXPECT_TRUE(j.at("chattering").is_null());
  const nlohmann::json& segments = j.at("segments");
  ASSERT_EQ(segments.size(), 3u);
  EXPECT_EQ(segments[0].at("settling_time").get<double>(), 0.5);
  EXPECT_EQ(segments[0].at("start").get<double>(), 0.0);
  EXPECT_EQ(segments[0].at("end").get<double>(), 0.75);
  EXPECT_EQ(segments[1].at("skipped"), true);
  EXPECT_TRUE(segments[1].at("settling_time").is_null());
  EXPECT_TRUE(segments[1].at("max_error_after_band").is_null());
  EXPECT_EQ(segments[2].at("skipped"), false);
  EXPECT_TRUE(segments[2].at("settling_time").is_null());

  joint.control = JointControlMetrics{3.5, 0.25, 7.0};
  const nlohmann::json with_control = joint;
  EXPECT_EQ(with_control.at("effort").get<double>(), 3.5);
  EXPECT_EQ(with_control.at("saturation_fraction").get<double>(), 0.25);
  EXPECT_EQ(with_control.at("chattering").get<double>(), 7.0);
  EXPECT_EQ(with_control.at("rmse"), j.at("rmse"));
}

// A joint's JSON has every joint key of the metric table, with the table's value, and none of
// the pulse summaries (its pulses are listed instead).
TEST(MetricsJsonTest, JointKeysAreTheMetricTables) {
  ThreeSteps s;
  JointMetrics joint;
  joint.tracking = ComputeTrackingMetrics(1, s.t, s.qd, AngleFromError(s.qd, s.e));
  joint.control = JointControlMetrics{3.5, 0.25, 7.0};
  const nlohmann::json j = joint;
  for (const MetricInfo& info : Metrics()) {
    const std::string key(info.key);
    ASSERT_EQ(j.contains(key), info.joint_key) << key;
    if (info.scope != MetricScope::kJoint) continue;  // the run's "tool" object has them
    const std::optional<double> value = info.value(joint);
    if (info.joint_key) {
      EXPECT_EQ(j.at(key), value ? nlohmann::json(*value) : nlohmann::json()) << key;
    }
  }
  EXPECT_TRUE(j.at("disturbances").is_array());
}

TEST(MetricsJsonTest, NonFiniteValuesAreRefused) {
  JointMetrics m;
  m.tracking.rmse = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(nlohmann::json(m).dump(), std::invalid_argument);
  m.tracking.rmse = 1.0;
  m.tracking.settling_time = std::numeric_limits<double>::infinity();
  EXPECT_NE(ThrownMessage([&] { nlohmann::json(m).dump(); }).find("'settling_time'"),
            std::string::npos);
  m.tracking.settling_time = 1.0;
  m.control = JointControlMetrics{};
  m.control->chattering = -std::numeric_limits<double>::infinity();
  EXPECT_NE(ThrownMessage([&] { nlohmann::json(m).dump(); }).find("'chattering'"),
            std::string::npos);
}

// ---- What comes after the transient, and the paper's window.

constexpr double kFineDt = 1.0 / 1024.0;  // s, exact in binary

// A step of 10° decaying with tau = 0.2 s onto a sinusoidal limit cycle of amplitude A that
// never enters the 2.5 % band (0.25°) for good: e = 10 e^(-t/0.2) + A sin(2 pi t), over
// 10.25 s, so that the run ends on a crest (|e| = A > band: not settled).
TEST(SteadyStateTest, SinusoidalLimitCycleGivesItsPeakToPeakAndRms) {
  constexpr double kA = 0.3;  // deg, above the 0.25° band
  const std::vector<double> t = Times(10 * 1024 + 256 + 1, kFineDt);
  std::vector<double> e(t.size()), qd(t.size(), 0.0);
  for (std::size_t k = 0; k < t.size(); ++k) {
    e[k] = 10.0 * std::exp(-t[k] / 0.2) + kA * std::sin(2 * M_PI * t[k]);
  }
  e[0] = 10.0;
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  ASSERT_EQ(m.segments.size(), 1u);
  EXPECT_FALSE(m.segments[0].settling_time.has_value()) << "never inside the band";
  // Peaks of the sine fall on samples (t = 8.25 and 8.75 s): peak to peak is exactly 2A.
  EXPECT_NEAR(m.segments[0].limit_cycle, 2 * kA, 1e-9);
  EXPECT_NEAR(m.limit_cycle, 2 * kA, 1e-9);
  // Never settled: the steady window starts 2 s into the segment, where the decay is
  // 10 e^-10 = 4.5e-4°; over [2, 10.25] the mean of sin² is exactly 1/2, so RMS = A/sqrt 2.
  ASSERT_TRUE(m.steady_rmse.has_value());
  EXPECT_NEAR(*m.steady_rmse, kA / std::sqrt(2.0), 2e-4);
  EXPECT_NEAR(*m.segments[0].steady_rmse, *m.steady_rmse, 1e-15);
}

// e = 10° for t < 1 s, 0.2° on [1, 2), 0.1° from 2 s: it settles at t = 1 s (the band is
// 0.25°), so the steady RMSE is over [1, 5], not over [2, 5].
TEST(SteadyStateTest, SteadyRmseStartsAtTheSettlingInstant) {
  const std::vector<double> t = Times(5 * 1024 + 1, kFineDt);
  std::vector<double> e(t.size()), qd(t.size(), 0.0);
  for (std::size_t k = 0; k < t.size(); ++k) e[k] = t[k] < 1.0 ? 10.0 : (t[k] < 2.0 ? 0.2 : 0.1);
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  ASSERT_TRUE(m.settling_time.has_value());
  EXPECT_DOUBLE_EQ(*m.settling_time, 1.0);
  ASSERT_TRUE(m.steady_rmse.has_value());
  // ∫e² over [1, 5]: 0.04·1 + 0.01·3, plus the trapezoid of the one interval at t = 2 where
  // e steps from 0.2 to 0.1: (0.04 + 0.01)/2·dt instead of 0.04·dt.
  const double integral = 0.04 * 1.0 + 0.01 * 3.0 + (0.025 - 0.04) * kFineDt;
  EXPECT_NEAR(*m.steady_rmse, std::sqrt(integral / 4.0), 1e-12);
  EXPECT_GT(*m.steady_rmse, 0.1 + 1e-3) << "a window from 2 s would give 0.1";
  EXPECT_NEAR(m.limit_cycle, 0.0, 1e-12) << "constant over the last 2 s";
}

// A segment whose error starts below 0.5° is skipped for settling but still has a steady
// window: the whole segment.
TEST(SteadyStateTest, SkippedSegmentIsSteadyFromItsStart) {
  const std::vector<double> t = Times(4 * 1024 + 1, kFineDt);
  std::vector<double> e(t.size(), 0.3), qd(t.size(), 0.0);
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  ASSERT_TRUE(m.segments[0].skipped);
  ASSERT_TRUE(m.steady_rmse.has_value());
  EXPECT_NEAR(*m.steady_rmse, 0.3, 1e-12);
}

// The paper's window: constant e = 2° for 20 s gives rmse_10s = 2 and iae_paper = 2 sqrt(10),
// while e = 0 after 10 s leaves them unchanged and halves the whole-run mean square.
TEST(PaperWindowTest, RmseAndIaeOverTheFirstTenSeconds) {
  const std::vector<double> t = Times(20 * 1024 + 1, kFineDt);
  std::vector<double> e(t.size(), 2.0), qd(t.size(), 0.0);
  JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  EXPECT_NEAR(m.rmse_10s, 2.0, 1e-12);
  EXPECT_NEAR(m.iae_paper, 2.0 * std::sqrt(10.0), 1e-12);
  for (std::size_t k = 0; k < t.size(); ++k) e[k] = t[k] <= 10.0 ? 2.0 : 0.0;
  m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  EXPECT_NEAR(m.rmse_10s, 2.0, 1e-12);
  EXPECT_NEAR(m.iae_paper, 2.0 * std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(m.rmse, std::sqrt(0.5) * 2.0, 1e-3);
}

TEST(PaperWindowTest, AShortRunIsItsOwnWindow) {
  const std::vector<double> t = Times(3 * 1024 + 1, kFineDt);
  std::vector<double> e(t.size(), 1.5), qd(t.size(), 0.0);
  const JointTrackingMetrics m = ComputeTrackingMetrics(1, t, qd, AngleFromError(qd, e));
  EXPECT_NEAR(m.rmse_10s, m.rmse, 1e-15);
  EXPECT_NEAR(m.iae_paper, 1.5 * std::sqrt(3.0), 1e-12);
}

// A knock at t = 5 s for 0.2 s on joint 2: the error ramps to P = 2° during the pulse, then
// decays as P e^(-(t - 5.2)/0.5). Peak deviation P; back inside 0.25° after
// 0.5 ln(P/0.25) = 0.5 ln 8 s.
TEST(DisturbanceTest, DecayingPulseResponseGivesItsPeakAndRecoveryTime) {
  const std::vector<double> t = Times(10 * 1024 + 1, kFineDt);
  std::vector<double> e(t.size()), qd(t.size(), 90.0);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double x = t[k];
    e[k] = x < 5.0 ? 0.0 : (x < 5.2 ? 2.0 * (x - 5.0) / 0.2 : 2.0 * std::exp(-(x - 5.2) / 0.5));
  }
  const std::vector<double> q = AngleFromError(qd, e);
  const std::vector<Pulse> pulses = {{2, 5.0, 0.2}};
  const std::vector<DisturbanceMetrics> d = ComputeDisturbanceMetrics(2, t, qd, q, pulses);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].peak_deviation, 2.0, 3e-3);  // the sample nearest t = 5.2
  ASSERT_TRUE(d[0].recovery_time.has_value());
  EXPECT_NEAR(*d[0].recovery_time, 0.5 * std::log(8.0), 2 * kFineDt);
  EXPECT_DOUBLE_EQ(d[0].window_end, 10.0);
  // The same pulse seen from joint 1: not its pulse.
  EXPECT_TRUE(ComputeDisturbanceMetrics(1, t, qd, q, pulses).empty());
}

TEST(DisturbanceTest, AResponseThatNeverRecoversBeforeTheNextPulseHasNoRecoveryTime) {
  const std::vector<double> t = Times(10 * 1024 + 1, kFineDt);
  std::vector<double> e(t.size()), qd(t.size(), 0.0);
  for (std::size_t k = 0; k < t.size(); ++k) e[k] = t[k] < 2.0 ? 0.0 : 1.0;  // knocked, stays off
  const std::vector<Pulse> pulses = {{1, 2.0, 0.2}, {3, 6.0, 0.2}};
  const auto d = ComputeDisturbanceMetrics(1, t, qd, AngleFromError(qd, e), pulses);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].window_end, 6.0);
  EXPECT_DOUBLE_EQ(d[0].peak_deviation, 1.0);
  EXPECT_FALSE(d[0].recovery_time.has_value());
  const std::vector<Pulse> unsorted = {{1, 6.0, 0.2}, {1, 2.0, 0.2}};
  EXPECT_THROW(ComputeDisturbanceMetrics(1, t, qd, AngleFromError(qd, e), unsorted),
               std::invalid_argument);
}

}  // namespace
}  // namespace eodbench
