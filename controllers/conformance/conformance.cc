#include "controllers/conformance/conformance.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <regex>
#include <set>
#include <stdexcept>

#include "controllers/common/number_text.h"
#include "controllers/conformance/nominal_plant.h"

namespace eodbench {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// A check returns an empty string when it passes, else why it failed.
using Check = std::function<std::string(const ControlLaw&, const ControllerContext&)>;

struct Sample {
  Measurement measurement;
  Reference reference;
};

// Random but plausible inputs around the exp2 pose.
std::vector<Sample> RandomSamples(std::uint64_t seed, int count, double period) {
  SplitMix random(seed);
  const Vec3 pose = Vec3(90, 120, 90) * kDegree;
  std::vector<Sample> samples(count);
  for (int k = 0; k < count; ++k) {
    Sample& s = samples[k];
    s.measurement.t = k * period;
    s.measurement.q = pose + random.Uniform3(-0.5, 0.5);
    s.measurement.qdot = random.Uniform3(-0.5, 0.5);
    s.measurement.u_applied = random.Uniform3(-12, 12);
    s.reference.q = pose + random.Uniform3(-0.5, 0.5);
    s.reference.qdot = random.Uniform3(-0.3, 0.3);
    s.reference.qddot = random.Uniform3(-2, 2);
  }
  return samples;
}

Vec3 Limits(const ControllerContext& context) {
  Vec3 limit;
  for (int i = 0; i < kJoints; ++i) limit[i] = context.model->parameters().motors[i].voltage_limit;
  return limit;
}

std::unique_ptr<Controller> Make(const ControlLaw& law, const ControllerContext& context) {
  return law.make(law.defaults(), context);
}

std::string InRange(const Vec3& u, const Vec3& limit, double t) {
  if (!u.allFinite()) return "non-finite volts at t = " + NumberText(t) + " s";
  for (int i = 0; i < kJoints; ++i) {
    if (std::abs(u[i]) > limit[i]) {
      return "u" + std::to_string(i + 1) + " = " + NumberText(u[i]) + " V is beyond the " +
             NumberText(limit[i]) + " V limit at t = " + NumberText(t) + " s";
    }
  }
  return "";
}

std::string Defaults(const ControlLaw& law, const ControllerContext& context) {
  const ParameterList defaults = law.defaults();
  if (law.summary.empty()) return "the law has no summary";
  std::set<std::string> names;
  const std::regex snake("[a-z][a-z0-9_]*");
  for (const Parameter& p : defaults) {
    if (!std::regex_match(p.name, snake))
      return "parameter name '" + p.name + "' is not snake_case";
    if (!names.insert(p.name).second) return "parameter " + p.name + " appears twice";
    if (p.unit.empty()) return "parameter " + p.name + " has no unit";
    if (p.description.empty()) return "parameter " + p.name + " has no description";
    if (!(p.min <= p.max)) return "parameter " + p.name + " has min > max";
  }
  if (Make(law, context) == nullptr) return "make() returned no controller for the defaults";
  const ParameterList reversed(defaults.rbegin(), defaults.rend());
  law.make(reversed, context);  // order does not matter
  ParameterList unknown = defaults;
  unknown.push_back({"no_such_parameter", "-", "", 0.0, 1.0, false, {0.5}});
  try {
    law.make(unknown, context);
    return "accepted an unknown parameter 'no_such_parameter'";
  } catch (const std::invalid_argument&) {
  }
  if (!defaults.empty()) {
    const ParameterList missing(defaults.begin() + 1, defaults.end());
    try {
      law.make(missing, context);
      return "accepted a list without '" + defaults.front().name + "'";
    } catch (const std::invalid_argument&) {
    }
  }
  return "";
}

std::string Ranges(const ControlLaw& law, const ControllerContext& context) {
  const ParameterList defaults = law.defaults();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < defaults.size(); ++k) {
    const Parameter& original = defaults[k];
    std::vector<std::vector<double>> bad;
    for (size_t j = 0; j < original.value.size(); ++j) {
      for (double v : {nan, original.max + std::abs(original.max) + 1.0,
                       original.min - std::abs(original.min) - 1.0, inf}) {
        std::vector<double> values = original.value;
        values[j] = v;
        bad.push_back(values);
      }
    }
    bad.push_back({original.value[0], original.value[0]});  // neither 1 nor 3 values
    for (const std::vector<double>& v : bad) {
      ParameterList parameters = defaults;
      parameters[k].value = v;
      try {
        law.make(parameters, context);
        return "accepted " + original.name + " = " + NumberText(v[0]) +
               (v.size() > 1 ? ", ... (" + std::to_string(v.size()) + " values)" : "");
      } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).find(original.name) == std::string::npos) {
          return "the message for a bad " + original.name + " does not name it: " + e.what();
        }
      }
    }
  }
  return "";
}

std::string Context(const ControlLaw& law, const ControllerContext& context) {
  ControllerContext none = context;
  none.model = nullptr;
  try {
    law.make(law.defaults(), none);
  } catch (const std::invalid_argument&) {
    return "";
  }
  return "accepted a context without a nominal model";
}

std::string Clamping(const ControlLaw& law, const ControllerContext& context) {
  const std::vector<Sample> samples = RandomSamples(7, 500, context.control_period);
  auto controller = Make(law, context);
  controller->Reset(samples[0].measurement, samples[0].reference);
  std::vector<double> signals(controller->SignalNames().size());
  const Vec3 limit = Limits(context);
  for (const Sample& s : samples) {
    const Vec3 u = controller->Update(s.measurement, s.reference);
    if (std::string why = InRange(u, limit, s.measurement.t); !why.empty()) return why;
    controller->ReadSignals(signals);
    for (double x : signals) {
      if (!std::isfinite(x)) return "a non-finite signal at t = " + NumberText(s.measurement.t);
    }
  }
  return "";
}

std::string ClosedLoop(const ControlLaw& law, const ControllerContext& context) {
  // An exp1-like sinusoid, faster, from rest at an offset pose.
  auto controller = Make(law, context);
  const Vec3 q0 = Vec3(85, 150, 85) * kDegree;
  NominalPlant plant(*context.model, q0);
  auto reference_at = [](double t) {
    Reference r;
    const Vec3 centre = Vec3(100, 130, 100) * kDegree;
    const Vec3 amplitude = Vec3(20, 15, 25) * kDegree;
    const double w = 2.0;
    r.q = centre + amplitude * std::sin(w * t);
    r.qdot = amplitude * (w * std::cos(w * t));
    r.qddot = amplitude * (-w * w * std::sin(w * t));
    return r;
  };
  const Vec3 limit = Limits(context);
  Measurement m;
  m.q = q0;
  controller->Reset(m, reference_at(0));
  const int substeps = 10;
  const double dt = context.control_period / substeps;
  for (int k = 0; k < 300; ++k) {
    m.t = k * context.control_period;
    m.q = plant.q();
    m.qdot = plant.qdot();
    const Vec3 u = controller->Update(m, reference_at(m.t));
    if (std::string why = InRange(u, limit, m.t); !why.empty()) return why;
    m.u_applied = u.cwiseMax(-limit).cwiseMin(limit);
    for (int j = 0; j < substeps; ++j) plant.Step(m.u_applied, dt);
    if (!plant.q().allFinite())
      return "the nominal plant left the finite numbers at t = " + NumberText(m.t);
  }
  return "";
}

std::string NonFinite(const ControlLaw& law, const ControllerContext& context) {
  auto controller = Make(law, context);
  const std::vector<Sample> samples = RandomSamples(11, 3, context.control_period);
  controller->Reset(samples[0].measurement, samples[0].reference);
  Sample bad = samples[1];
  bad.measurement.q[1] = std::numeric_limits<double>::quiet_NaN();
  bad.reference.qddot[2] = std::numeric_limits<double>::infinity();
  const Vec3 limit = Limits(context);
  if (std::string why = InRange(controller->Update(bad.measurement, bad.reference), limit, 0.01);
      !why.empty()) {
    return "on a NaN input: " + why;
  }
  if (std::string why =
          InRange(controller->Update(samples[2].measurement, samples[2].reference), limit, 0.02);
      !why.empty()) {
    return "after a NaN input: " + why;
  }
  std::vector<double> signals(controller->SignalNames().size());
  controller->ReadSignals(signals);
  for (double x : signals) {
    if (!std::isfinite(x)) return "a NaN input poisoned a signal";
  }
  return "";
}

std::string Determinism(const ControlLaw& law, const ControllerContext& context) {
  const std::vector<Sample> samples = RandomSamples(3, 300, context.control_period);
  auto a = Make(law, context);
  auto b = Make(law, context);
  a->Reset(samples[0].measurement, samples[0].reference);
  b->Reset(samples[0].measurement, samples[0].reference);
  std::vector<double> sa(a->SignalNames().size()), sb(b->SignalNames().size());
  for (const Sample& s : samples) {
    const Vec3 ua = a->Update(s.measurement, s.reference);
    const Vec3 ub = b->Update(s.measurement, s.reference);
    if (std::memcmp(ua.data(), ub.data(), sizeof(double) * kJoints) != 0) {
      return "two instances gave different volts at t = " + NumberText(s.measurement.t);
    }
    a->ReadSignals(sa);
    b->ReadSignals(sb);
    if (sa.size() != sb.size() ||
        std::memcmp(sa.data(), sb.data(), sizeof(double) * sa.size()) != 0) {
      return "two instances gave different signals at t = " + NumberText(s.measurement.t);
    }
  }
  return "";
}

std::string Reset(const ControlLaw& law, const ControllerContext& context) {
  const std::vector<Sample> samples = RandomSamples(5, 200, context.control_period);
  auto fresh = Make(law, context);
  auto used = Make(law, context);
  used->Reset(samples[100].measurement, samples[100].reference);
  for (int k = 100; k < 200; ++k) used->Update(samples[k].measurement, samples[k].reference);
  fresh->Reset(samples[0].measurement, samples[0].reference);
  used->Reset(samples[0].measurement, samples[0].reference);
  for (int k = 0; k < 100; ++k) {
    const Vec3 uf = fresh->Update(samples[k].measurement, samples[k].reference);
    const Vec3 uu = used->Update(samples[k].measurement, samples[k].reference);
    if (std::memcmp(uf.data(), uu.data(), sizeof(double) * kJoints) != 0) {
      return "after Reset() a used instance differs from a fresh one at sample " +
             std::to_string(k);
    }
  }
  return "";
}

std::string Allocation(const ControlLaw& law, const ControllerContext& context) {
  // The counter must see what it looks for.
  const long long probe = HeapAllocations();
  delete new std::vector<double>(100);
  if (HeapAllocations() - probe < 1) return "the allocation counter is not linked in";
  const std::vector<Sample> samples = RandomSamples(9, 200, context.control_period);
  auto controller = Make(law, context);
  controller->Reset(samples[0].measurement, samples[0].reference);
  std::vector<double> signals(controller->SignalNames().size());
  controller->ReadSignals(signals);  // a first call may build a static name table
  Vec3 sum = Vec3::Zero();
  const long long before = HeapAllocations();
  for (const Sample& s : samples) {
    sum += controller->Update(s.measurement, s.reference);
    controller->ReadSignals(signals);
  }
  const long long allocations = HeapAllocations() - before;
  if (allocations != 0) {
    return std::to_string(allocations) + " heap allocations in 200 Update() + ReadSignals() calls";
  }
  return sum.allFinite() ? "" : "non-finite volts";
}

std::string Signals(const ControlLaw& law, const ControllerContext& context) {
  auto controller = Make(law, context);
  const auto names = controller->SignalNames();
  std::set<std::string> unique;
  const std::regex pattern("[a-z][a-z0-9_]*[1-3]");
  for (const std::string& n : names) {
    if (!std::regex_match(n, pattern))
      return "signal name '" + n + "' is not snake_case ending in 1..3";
    if (!unique.insert(n).second) return "signal " + n + " appears twice";
  }
  const std::vector<double> sentinel(names.size() + 1, -12345.0);
  std::vector<double> out = sentinel;
  const std::vector<Sample> samples = RandomSamples(1, 5, context.control_period);
  controller->Reset(samples[0].measurement, samples[0].reference);
  for (const Sample& s : samples) controller->Update(s.measurement, s.reference);
  controller->ReadSignals(std::span<double>(out.data(), names.size()));
  for (size_t k = 0; k < names.size(); ++k) {
    if (out[k] == -12345.0) return "signal " + names[k] + " was not written";
  }
  if (out.back() != -12345.0) return "ReadSignals() wrote past the end";
  if (controller->SignalNames().size() != names.size() ||
      controller->SignalNames().data() != names.data()) {
    return "SignalNames() changed after running";
  }
  return "";
}

const std::vector<std::pair<std::string, Check>>& Checks() {
  static const std::vector<std::pair<std::string, Check>> kChecks = {
      {"defaults", Defaults},       {"ranges", Ranges},
      {"context", Context},         {"clamping", Clamping},
      {"closed-loop", ClosedLoop},  {"non-finite", NonFinite},
      {"determinism", Determinism}, {"reset", Reset},
      {"allocation", Allocation},   {"signals", Signals},
  };
  return kChecks;
}

}  // namespace

const std::vector<std::string>& ConformanceChecks() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const auto& [name, check] : Checks()) names.push_back(name);
    return names;
  }();
  return kNames;
}

std::vector<ConformanceResult> CheckConformance(const ControlLaw& law,
                                                const ControllerContext& context) {
  std::vector<ConformanceResult> results;
  for (const auto& [name, check] : Checks()) {
    ConformanceResult r{name, false, ""};
    try {
      r.detail = check(law, context);
      r.passed = r.detail.empty();
    } catch (const std::exception& e) {
      r.detail = std::string("threw: ") + e.what();
    } catch (...) {
      r.detail = "threw something that is not a std::exception";
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace eodbench
