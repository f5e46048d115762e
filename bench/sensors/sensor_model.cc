#include "bench/sensors/sensor_model.h"

#include <cmath>
#include <numbers>

namespace eodbench {

SensorModel::SensorModel(const SensorConfig& config, double sample_period)
    : config_(config),
      period_(sample_period),
      step_(2.0 * std::numbers::pi / std::ldexp(1.0, config.encoder_bits)),
      pole_(std::exp(-2.0 * std::numbers::pi * config.velocity_cutoff_hz * sample_period)),
      rng_(config.seed),
      noise_(0.0, config.noise_std_deg * std::numbers::pi / 180.0) {}

Vec3 SensorModel::Read(const Vec3& q_true) {
  Vec3 q;
  for (int i = 0; i < kJoints; ++i) {
    const double noisy = config_.noise_std_deg > 0 ? q_true[i] + noise_(rng_) : q_true[i];
    q[i] = step_ * std::round(noisy / step_);
  }
  return q;
}

void SensorModel::Reset(const Vec3& q_true, const Vec3& qdot_true) {
  rng_.seed(config_.seed);
  noise_.reset();
  if (config_.mode == SensorConfig::Mode::kIdeal) {
    last_q_ = q_true;
    rate_ = qdot_true;
    return;
  }
  last_q_ = Read(q_true);
  rate_ = Vec3::Zero();
}

Vec3 SensorModel::Sample(const Vec3& q_true, const Vec3& qdot_true, Vec3* qdot_estimate) {
  if (config_.mode == SensorConfig::Mode::kIdeal) {
    *qdot_estimate = qdot_true;
    return q_true;
  }
  const Vec3 q = Read(q_true);
  const Vec3 difference = (q - last_q_) / period_;
  rate_ = pole_ * rate_ + (1.0 - pole_) * difference;
  last_q_ = q;
  *qdot_estimate = rate_;
  return q;
}

}  // namespace eodbench
