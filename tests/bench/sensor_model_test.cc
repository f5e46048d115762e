#include "bench/sensors/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(SensorModel, QuantizesToTwelveBitSteps) {
  SensorModel sensors(SensorConfig{}, 0.01);
  EXPECT_NEAR(sensors.quantization_step() / kDeg, 360.0 / 4096.0, 1e-12);
  sensors.Reset(Vec3::Zero(), Vec3::Zero());
  Vec3 rate;
  const double step = sensors.quantization_step();
  for (double angle : {0.0, 0.3, 1.234567, 2.9, -1.7}) {
    const Vec3 q = sensors.Sample(Vec3::Constant(angle), Vec3::Zero(), &rate);
    const double counts = q[0] / step;
    EXPECT_NEAR(counts, std::round(counts), 1e-9);          // a whole number of counts
    EXPECT_LE(std::abs(q[0] - angle), 0.5 * step + 1e-15);  // the nearest one
  }
}

TEST(SensorModel, RateFilterStepResponseFollowsFirstOrderLaw) {
  // A ramp of constant speed makes the backward difference a step of that speed; at every
  // sample the estimate must be w (1 - exp(-2 pi 15 t)). No quantization error: bits = 24
  // and a speed that is a whole number of counts per sample.
  SensorConfig config;
  config.encoder_bits = 24;
  const double ts = 0.01;
  SensorModel sensors(config, ts);
  const double step = sensors.quantization_step();
  const double speed = 1000 * step / ts;  // rad/s
  sensors.Reset(Vec3::Zero(), Vec3::Zero());
  Vec3 rate;
  for (int k = 1; k <= 30; ++k) {
    const double t = k * ts;
    sensors.Sample(Vec3::Constant(speed * t), Vec3::Zero(), &rate);
    const double expected = speed * (1 - std::exp(-2 * std::numbers::pi * 15 * t));
    EXPECT_NEAR(rate[0], expected, 1e-9 * speed) << "at sample " << k;
  }
}

TEST(SensorModel, FirstSampleAtRestReadsZeroRate) {
  SensorModel sensors(SensorConfig{}, 0.01);
  const Vec3 q0(1.5, 2.1, 1.5);
  sensors.Reset(q0, Vec3::Zero());
  Vec3 rate;
  sensors.Sample(q0, Vec3::Zero(), &rate);
  EXPECT_EQ(rate, Vec3::Zero());
}

TEST(SensorModel, SeededNoiseIsReproducibleAndSeedDependent) {
  SensorConfig config;
  config.noise_std_deg = 0.5;
  config.seed = 7;
  auto readings = [](const SensorConfig& c) {
    SensorModel sensors(c, 0.01);
    sensors.Reset(Vec3::Zero(), Vec3::Zero());
    std::vector<double> out;
    Vec3 rate;
    for (int k = 0; k < 100; ++k)
      out.push_back(sensors.Sample(Vec3::Constant(1.0), Vec3::Zero(), &rate)[1]);
    return out;
  };
  const auto a = readings(config), b = readings(config);
  EXPECT_EQ(a, b);
  config.seed = 8;
  EXPECT_NE(a, readings(config));
  // And it really is noise of about the requested size.
  double sum2 = 0;
  for (double x : a) sum2 += (x - 1.0) * (x - 1.0);
  EXPECT_NEAR(std::sqrt(sum2 / a.size()) / kDeg, 0.5, 0.15);
}

TEST(SensorModel, IdealModePassesTheTrueStateThrough) {
  SensorConfig config;
  config.mode = SensorConfig::Mode::kIdeal;
  SensorModel sensors(config, 0.01);
  sensors.Reset(Vec3::Zero(), Vec3::Zero());
  Vec3 rate;
  const Vec3 q = sensors.Sample(Vec3(0.1234567, 1, 2), Vec3(3, 4, 5), &rate);
  EXPECT_EQ(q, Vec3(0.1234567, 1, 2));
  EXPECT_EQ(rate, Vec3(3, 4, 5));
}

}  // namespace
}  // namespace eodbench
