#ifndef EODBENCH_BENCH_SCENARIO_REFERENCE_H_
#define EODBENCH_BENCH_SCENARIO_REFERENCE_H_

#include <vector>

#include "controllers/common/types.h"

namespace eodbench {

// One term of an analytic reference, in degrees and seconds:
//   kCos: A cos(w t + phi)    kSin: A sin(w t + phi)    kExp: A exp(r t)
struct ReferenceTerm {
  enum class Kind { kCos, kSin, kExp };
  Kind kind = Kind::kCos;
  double amplitude = 0.0;  // deg
  double omega = 0.0;      // rad/s (cos, sin)
  double phase = 0.0;      // rad (cos, sin)
  double rate = 0.0;       // 1/s (exp)
};

// qd_i(t) = offset_i + sum of terms_i(t), with analytic first and second derivatives.
struct AnalyticJoint {
  double offset = 0.0;  // deg
  std::vector<ReferenceTerm> terms;
};

// Piecewise-constant targets: from times[k] on, the reference is values[k] (deg).
struct StepTable {
  std::vector<double> times;  // s, strictly increasing, times[0] == 0
  std::vector<Vec3> values;   // deg
};

// The desired joint motion of a scenario. Evaluate() returns SI units (rad, rad/s, rad/s^2)
// for the controllers; steps have zero rate and acceleration (the paper's step references are
// fed to the controllers as they are, unfiltered).
class ReferenceTrajectory {
 public:
  static ReferenceTrajectory Analytic(std::vector<AnalyticJoint> joints);  // kJoints entries
  static ReferenceTrajectory Steps(StepTable table);

  Reference Evaluate(double t) const;

 private:
  bool steps_ = false;
  std::vector<AnalyticJoint> joints_;
  StepTable table_;
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SCENARIO_REFERENCE_H_
