// Cost of one physics step of the plant with every real-arm effect on (the effects of
// scenarios/real-arm/exp3.json, plus a torque pulse and a payload arriving mid-run) against
// the ideal plant, both driven by the same voltages: each alone, then both interleaved in one
// loop, whose ratio it prints at the end (measured in the same run); the goal is <= 1.5.
//
//   build/tests/plant_effects_benchmark --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "bench/plant/plant.h"
#include "bench/plant/plant_model.h"
#include "bench/scenario/scenario.h"
#include "tests/benchmarks/counter_reporter.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kSource = EODBENCH_SOURCE_DIR;

PlantEffects EveryEffect() {
  PlantEffects e = ReadScenario(kSource + "/scenarios/real-arm/exp3.json").plant;
  e.disturbances.push_back({1, 0.0, 1e6, 15.0});  // active all the time
  e.payload_attach_at = 1.0;
  return e;
}

const Vec3 kStart(90 * kDeg, 120 * kDeg, 90 * kDeg);

// The command at step k: a new one every 10 steps, as at Ts = 10 ms.
Vec3 CommandAt(long long k) {
  const double t = 0.001 * static_cast<double>(k);
  return Vec3(12 * std::sin(t), 8 * std::sin(1.3 * t), -10 * std::sin(0.7 * t));
}

// One step per iteration; after a minute of arm time, start again from rest.
void StepLoop(benchmark::State& state, Plant& plant) {
  plant.Reset(kStart);
  long long k = 0;
  for (auto _ : state) {
    if (k % 10 == 0) plant.Command(CommandAt(k));
    plant.Step();
    if (++k == 60000) {
      k = 0;
      plant.Reset(kStart);
    }
  }
  benchmark::DoNotOptimize(plant.q());
}

Plant IdealPlant(const mjModel& model) { return Plant(model, 10.0, 0.001); }

ModelPtr RealArmModel(const PlantEffects& effects) {
  return BuildBacklashModel(kSource + "/models/eod3.xml", effects.backlash_deg * kDeg);
}

void BM_IdealPlantStep(benchmark::State& state) {
  ModelPtr model = LoadModel(kSource + "/models/eod3.xml");
  Plant plant = IdealPlant(*model);
  StepLoop(state, plant);
}
BENCHMARK(BM_IdealPlantStep);

void BM_RealArmPlantStep(benchmark::State& state) {
  const PlantEffects effects = EveryEffect();
  ModelPtr model = RealArmModel(effects);
  Plant plant(*model, 10.0, 0.001, effects);
  StepLoop(state, plant);
}
BENCHMARK(BM_RealArmPlantStep);

// Both plants in one loop, one step of each per iteration, each timed on its own: whatever
// else the machine does slows both alike, so the ratio holds even when the times do not.
void BM_RealArmOverIdeal(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  ModelPtr ideal_model = LoadModel(kSource + "/models/eod3.xml");
  Plant ideal = IdealPlant(*ideal_model);
  const PlantEffects effects = EveryEffect();
  ModelPtr real_model = RealArmModel(effects);
  Plant real(*real_model, 10.0, 0.001, effects);
  ideal.Reset(kStart);
  real.Reset(kStart);
  double ideal_ns = 0.0, real_ns = 0.0;
  long long k = 0, steps = 0;
  for (auto _ : state) {
    if (k % 10 == 0) {
      ideal.Command(CommandAt(k));
      real.Command(CommandAt(k));
    }
    const auto t0 = Clock::now();
    ideal.Step();
    const auto t1 = Clock::now();
    real.Step();
    const auto t2 = Clock::now();
    ideal_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
    real_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
    ++steps;
    if (++k == 60000) {
      k = 0;
      ideal.Reset(kStart);
      real.Reset(kStart);
    }
  }
  state.counters["ideal_ns"] = ideal_ns / static_cast<double>(steps);
  state.counters["real_arm_ns"] = real_ns / static_cast<double>(steps);
  state.counters["ratio"] = real_ns / ideal_ns;
}
BENCHMARK(BM_RealArmOverIdeal);

}  // namespace
}  // namespace eodbench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  eodbench::CounterReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  if (reporter.has("ratio")) {
    std::printf(
        "real-arm plant / ideal plant, per step, interleaved in one loop: %.3f "
        "(%.0f ns / %.0f ns; goal <= 1.5)\n",
        reporter.counter("ratio"), reporter.counter("real_arm_ns"), reporter.counter("ideal_ns"));
  }
  benchmark::Shutdown();
  return 0;
}
