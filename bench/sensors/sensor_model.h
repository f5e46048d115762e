#ifndef EODBENCH_BENCH_SENSORS_SENSOR_MODEL_H_
#define EODBENCH_BENCH_SENSORS_SENSOR_MODEL_H_

#include <cstdint>
#include <random>
#include <vector>

#include "controllers/common/types.h"

namespace eodbench {

// How the controller perceives the arm (scenarios/README.md, `sensors`).
struct SensorConfig {
  enum class Mode { kRealistic, kIdeal };
  Mode mode = Mode::kRealistic;
  int encoder_bits = 12;             // AS5600: 4096 counts per turn
  double velocity_cutoff_hz = 15.0;  // Hz, first-order low-pass on the differenced angle
  double noise_std_deg = 0.0;        // deg, Gaussian noise added to the angle before quantizing
  std::uint64_t seed = 1;            // for the noise
  int latency_samples = 0;           // samples, d: the controller sees the reading of k - d
};

// The real loop's sensing, sampled at the control instants:
//   realistic: q_k  = step * round((q_true + n_k) / step),  step = 2 pi / 2^bits,
//                     n_k ~ N(0, noise_std) (seeded, 0 by default)
//              v_k  = (q_k - q_(k-1)) / Ts
//              qd_k = a qd_(k-1) + (1 - a) v_k,  a = exp(-2 pi f_c Ts)
//     (the exact discretization of 1/(tau s + 1) for an input held over each sample, so the
//     filter's step response at the samples is exactly 1 - exp(-2 pi f_c t)).
//   ideal:     q_k = q_true, qd_k = qdot_true.
// With latency d (the I2C -> RS485 -> RS232 chain of the arm), the controller at sample k gets
// what the sensors above produced at sample k - d: the whole chain, rate estimate included,
// runs on the delayed stream, so its output is the zero-latency output shifted by d samples.
// For k < d there is nothing yet: it gets the reading taken at Reset (the arm at rest before
// the start) and a rate of 0.
// Quantization is round-to-nearest on the unwrapped angle: the joints stay within one turn of
// the encoder, so the wrap at 360 deg never matters here (the references span 56..180 deg).
class SensorModel {
 public:
  SensorModel(const SensorConfig& config, double sample_period);

  // starts at rest at q_true: the filter and the difference start from the first reading,
  // so the first rate estimate is 0 rather than a jump.
  void Reset(const Vec3& q_true, const Vec3& qdot_true);

  // one sample; returns the measured angles and writes the rate estimate. Allocates nothing.
  Vec3 Sample(const Vec3& q_true, const Vec3& qdot_true, Vec3* qdot_estimate);

  double quantization_step() const { return step_; }  // rad
  double filter_pole() const { return pole_; }        // a

 private:
  Vec3 Read(const Vec3& q_true);
  // The chain without latency: returns q_k and writes qd_k.
  Vec3 Measure(const Vec3& q_true, const Vec3& qdot_true, Vec3* qdot_estimate);

  SensorConfig config_;
  double period_;
  double step_;
  double pole_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
  Vec3 last_q_ = Vec3::Zero();
  Vec3 rate_ = Vec3::Zero();
  // Latency: the last d + 1 outputs of Measure(), oldest at next_.
  std::vector<Vec3> delayed_q_;
  std::vector<Vec3> delayed_rate_;
  size_t next_ = 0;
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SENSORS_SENSOR_MODEL_H_
