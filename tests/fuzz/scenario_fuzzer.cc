// libFuzzer target: the scenario reader. Bytes -> ParseJsonText (as ReadJsonFile) ->
// ParseScenario, then every controller the scenario could run is built from it
// (MakeRunPlan, which applies the scenario's "controllers" overrides and, for replay,
// its "voltages").
//
// Expected outcomes: JSON that ReadJsonFile refuses (the input is then kept out of the
// corpus) or an InputError. A crash, a sanitizer report, any other exception, or an
// accepted scenario that breaks a promise of scenario.h (checked below) is a finding.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bench/io/input_error.h"
#include "bench/plant/effect_table.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/run_plan.h"
#include "bench/scenario/scenario.h"
#include "tests/controllers/test_plant.h"
#include "tests/fuzz/fuzz_support.h"

namespace eodbench {
namespace {

using fuzz::Finding;

void CheckAccepted(const Scenario& s) {
  if (!(s.duration > 0 && s.duration <= kMaxDuration)) Finding("duration out of range");
  if (!(s.timestep >= kMinTimestep && s.timestep <= kMaxTimestep)) Finding("timestep out of range");
  if (s.StepsPerSample() < 1) Finding("control period shorter than one timestep");
  if (s.PhysicsSteps() < s.StepsPerSample()) Finding("duration shorter than one control period");
  if (!s.initial_pose_deg.allFinite()) Finding("non-finite initial pose");
  if (!(s.payload_mass >= 0 && s.payload_mass <= kMaxPayload)) Finding("payload out of range");
  const PlantEffects& p = s.plant;
  auto within = [](const Vec3& v, double min, double max) {
    return v.allFinite() && v.minCoeff() >= min && v.maxCoeff() <= max;
  };
  for (const EffectEntry& e : Effects()) {
    const std::optional<Vec3> v = EffectValue(e.effect, p, s.sensors);
    if (v && !within(*v, e.legal.min, e.legal.max)) Finding(e.Path() + " out of range");
    if (!v && !e.optional()) Finding(e.Path() + " absent");
  }
  for (const TorquePulse& pulse : p.disturbances) {
    if (pulse.joint < 0 || pulse.joint >= kJoints) Finding("pulse on no joint");
    if (!(pulse.t >= 0 && pulse.t <= s.duration)) Finding("pulse outside the run");
    if (!(pulse.duration >= s.timestep)) Finding("pulse shorter than a step");
    if (!(std::abs(pulse.torque) <= kMaxPulseTorqueNm)) Finding("pulse torque out of range");
  }
  if (p.payload_attach_at &&
      !(*p.payload_attach_at >= 0 && *p.payload_attach_at <= s.duration && s.payload_mass > 0)) {
    Finding("payload attached outside the run or without a payload");
  }
  for (const double t : {0.0, 0.5 * s.duration, s.duration}) {
    const Reference r = s.reference.Evaluate(t);
    if (!r.q.allFinite() || !r.qdot.allFinite() || !r.qddot.allFinite()) {
      Finding("non-finite reference at t = " + std::to_string(t));
    }
  }
}

void Run(const nlohmann::json& json) {
  const Scenario scenario = ParseScenario(json, "fuzz.json", "/nonexistent/scenarios");
  CheckAccepted(scenario);
  for (const LawEntry& entry : Catalog()) {
    const std::string& name = entry.law.name;
    try {
      // The scenario's own control period, as PreparedScenario::Context() gives it.
      const ControllerContext context{&TestModel(), scenario.control_period};
      const RunPlan built = MakeRunPlan(scenario, context, {.law = name});
      if (built.controller == nullptr) Finding("MakeRunPlan built no controller for " + name);
    } catch (const InputError&) {
      // expected: bad overrides, an unknown controller among them, or replay without a schedule
    }
  }
}

}  // namespace
}  // namespace eodbench

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  nlohmann::json json;
  // Refused by ReadJsonFile: keep it out of the corpus.
  if (!eodbench::fuzz::ParseJson(eodbench::fuzz::Text(data, size), json)) return -1;
  try {
    eodbench::Run(json);
  } catch (const eodbench::InputError&) {
    // expected: a refused scenario
  } catch (const std::exception& e) {
    eodbench::fuzz::UnexpectedException(e);
  }
  return 0;
}
