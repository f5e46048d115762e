#include "bench/scenario/reference.h"

#include <cmath>
#include <numbers>

namespace eodbench {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}  // namespace

ReferenceTrajectory ReferenceTrajectory::Analytic(std::vector<AnalyticJoint> joints) {
  ReferenceTrajectory r;
  r.joints_ = std::move(joints);
  return r;
}

ReferenceTrajectory ReferenceTrajectory::Steps(StepTable table) {
  ReferenceTrajectory r;
  r.steps_ = true;
  r.table_ = std::move(table);
  return r;
}

Reference ReferenceTrajectory::Evaluate(double t) const {
  Reference ref;
  if (steps_) {
    size_t k = 0;
    while (k + 1 < table_.times.size() && table_.times[k + 1] <= t) ++k;
    ref.q = table_.values[k] * kRadPerDeg;
    return ref;
  }
  for (int i = 0; i < kJoints; ++i) {
    const AnalyticJoint& joint = joints_[i];
    double q = joint.offset, v = 0.0, a = 0.0;
    for (const ReferenceTerm& term : joint.terms) {
      const double A = term.amplitude;
      switch (term.kind) {
        case ReferenceTerm::Kind::kCos: {
          const double x = term.omega * t + term.phase;
          q += A * std::cos(x);
          v += -A * term.omega * std::sin(x);
          a += -A * term.omega * term.omega * std::cos(x);
          break;
        }
        case ReferenceTerm::Kind::kSin: {
          const double x = term.omega * t + term.phase;
          q += A * std::sin(x);
          v += A * term.omega * std::cos(x);
          a += -A * term.omega * term.omega * std::sin(x);
          break;
        }
        case ReferenceTerm::Kind::kExp: {
          const double e = std::exp(term.rate * t);
          q += A * e;
          v += A * term.rate * e;
          a += A * term.rate * term.rate * e;
          break;
        }
      }
    }
    ref.q[i] = q * kRadPerDeg;
    ref.qdot[i] = v * kRadPerDeg;
    ref.qddot[i] = a * kRadPerDeg;
  }
  return ref;
}

}  // namespace eodbench
