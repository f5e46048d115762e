// libFuzzer target: the --params mapping. Bytes -> ParseJsonText -> ApplyOverrides
// onto each registered control law's defaults -> entry.make(parameters, context) with the
// hand-typed nominal plant of tests/controllers/test_plant.h -> Reset and a few Updates.
//
// Expected outcomes: JSON that ReadJsonFile refuses (the input is then kept out of the
// corpus), an InputError from ApplyOverrides, or std::invalid_argument from the constructor.
// A crash, a sanitizer report, any other exception, or a controller that was built from
// accepted parameters and answers a small, finite tracking error with a non-finite voltage
// is a finding.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "bench/catalog/control_laws.h"
#include "bench/io/input_error.h"
#include "bench/runner/controller_setup.h"
#include "tests/controllers/test_plant.h"
#include "tests/fuzz/fuzz_support.h"

namespace eodbench {
namespace {

using fuzz::Finding;

// A few samples near a pose away from every singularity, 0.1 rad behind the reference.
void Exercise(const std::string& name, Controller& controller) {
  Reference reference;
  reference.q = Vec3(1.5, 2.5, 1.5);
  Measurement measurement;
  measurement.q = reference.q;
  controller.Reset(measurement, reference);
  for (int k = 1; k <= 5; ++k) {
    measurement.t = k * kTestControlPeriod;
    measurement.q = reference.q - Vec3::Constant(0.1);
    const Vec3 u = controller.Update(measurement, reference);
    if (!u.allFinite()) Finding(name + ": non-finite voltage at sample " + std::to_string(k));
    measurement.u_applied = ClampVolts(u);
  }
}

void Run(const nlohmann::json& overrides) {
  ControllerContext context = TestContext();
  for (const std::string& name : ClosedLoopLawNames()) {
    const ControlLaw& entry = FindInCatalog(name)->law;
    ParameterList parameters = entry.defaults();
    try {
      ApplyOverrides(parameters, overrides, "fuzz-params.json", "");
    } catch (const InputError&) {
      continue;  // expected: unknown name, wrong shape, out of range
    }
    std::unique_ptr<Controller> controller;
    try {
      controller = entry.make(parameters, context);
    } catch (const std::invalid_argument&) {
      continue;  // expected: a combination the constructor refuses
    }
    if (controller == nullptr) Finding(entry.name + ": make returned no controller");
    Exercise(entry.name, *controller);
  }
}

}  // namespace
}  // namespace eodbench

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  nlohmann::json overrides;
  // Refused by ReadJsonFile: keep it out of the corpus.
  if (!eodbench::fuzz::ParseJson(eodbench::fuzz::Text(data, size), overrides)) return -1;
  try {
    eodbench::Run(overrides);
  } catch (const std::exception& e) {
    eodbench::fuzz::UnexpectedException(e);
  }
  return 0;
}
