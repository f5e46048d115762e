// Cost of one Controller::Update() per registered law, in ns per call, beside the cost of
// the nominal model's M_T(q) alone (one recursive Newton-Euler pass per column) so the
// figure also reads as a ratio. The arm's ESP32 has 10 ms per sample; the goal is < 2 us.
//
//   build/tests/controllers_benchmark --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <array>
#include <string>

#include "bench/catalog/control_laws.h"
#include "controllers/common/nominal_model.h"
#include "tests/controllers/test_plant.h"

namespace eodbench {
namespace {

// A fixed ring of plausible inputs, so the loop is not one repeated constant.
struct Inputs {
  static constexpr int kCount = 64;
  std::array<Measurement, kCount> measurement;
  std::array<Reference, kCount> reference;
  Inputs() {
    TestRandom random(1);
    const Vec3 pose = Vec3(100, 130, 100) * kDegree;
    for (int k = 0; k < kCount; ++k) {
      measurement[k].t = 0.01 * k;
      measurement[k].q = pose + random.Uniform3(-0.3, 0.3);
      measurement[k].qdot = random.Uniform3(-0.3, 0.3);
      measurement[k].u_applied = random.Uniform3(-12, 12);
      reference[k].q = pose + random.Uniform3(-0.3, 0.3);
      reference[k].qdot = random.Uniform3(-0.2, 0.2);
      reference[k].qddot = random.Uniform3(-1, 1);
    }
  }
};

void BM_VoltageMassMatrix(benchmark::State& state) {
  const Inputs inputs;
  const NominalModel& model = TestModel();
  int k = 0;
  for (auto _ : state) {
    Mat3 m = model.VoltageMassMatrix(inputs.measurement[k].q);
    benchmark::DoNotOptimize(m);
    k = (k + 1) % Inputs::kCount;
  }
}
BENCHMARK(BM_VoltageMassMatrix);

void BM_Update(benchmark::State& state, const std::string& name) {
  const Inputs inputs;
  const ControlLaw& law = FindInCatalog(name)->law;
  auto controller = law.make(law.defaults(), TestContext());
  controller->Reset(inputs.measurement[0], inputs.reference[0]);
  int k = 0;
  for (auto _ : state) {
    Vec3 u = controller->Update(inputs.measurement[k], inputs.reference[k]);
    benchmark::DoNotOptimize(u);
    k = (k + 1) % Inputs::kCount;
  }
}

// One benchmark per registry entry, named Update/<law>.
const bool kRegistered = [] {
  for (const std::string& name : ClosedLoopLawNames()) {
    benchmark::RegisterBenchmark(("BM_Update/" + name).c_str(), BM_Update, name);
  }
  return true;
}();

}  // namespace
}  // namespace eodbench

BENCHMARK_MAIN();
