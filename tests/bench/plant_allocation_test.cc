// The simulation loop allocates nothing per step, with every real-arm effect on: the plant's
// Command/Step and the sensors' Sample. Counted by the conformance library's replacement of
// every global operator new, aligned and nothrow forms included
// (controllers/conformance/allocation_counter.cc, tested in tests/controllers/conformance/);
// MuJoCo steps in its own preallocated mjData arena.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "bench/plant/plant.h"
#include "bench/plant/plant_model.h"
#include "bench/sensors/sensor_model.h"
#include "controllers/conformance/conformance.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The counter is the one this binary's operator new goes through.
TEST(PlantAllocation, TheCounterSeesAnAllocation) {
  const long long before = HeapAllocations();
  auto* v = new std::vector<double>(100);
  EXPECT_EQ(HeapAllocations() - before, 2);  // the vector and its elements
  delete v;
}

TEST(PlantAllocation, StepsWithEveryEffectOnAllocateNothing) {
  PlantEffects e;
  e.worm_efficiency = Vec3::Constant(0.4);
  e.backlash_deg = Vec3::Constant(1.0);
  e.deadband_v = Vec3::Constant(1.0);
  e.supply_v = Vec3::Constant(11.5);
  e.resistance_scale = Vec3::Constant(1.2);
  e.mass_scale = Vec3::Constant(1.1);
  e.disturbances.push_back({1, 0.2, 0.3, 40.0});
  e.payload_attach_at = 0.5;
  ModelPtr model = BuildBacklashModel(testing::ModelPath(), e.backlash_deg * kDeg);
  Plant plant(*model, 10.0, 0.001, e);
  SensorConfig config;
  config.latency_samples = 3;
  config.noise_std_deg = 0.1;
  SensorModel sensors(config, 0.01);
  plant.Reset(Vec3(90, 120, 90) * kDeg);
  sensors.Reset(plant.q(), plant.qdot());

  const long long before = HeapAllocations();
  Vec3 rate;
  for (int k = 0; k < 1000; ++k) {  // across the pulse and the payload's arrival
    if (k % 10 == 0) {
      sensors.Sample(plant.q(), plant.qdot(), &rate);
      plant.Command(Vec3(12 * std::sin(0.01 * k), -8, 0.5));
    }
    plant.Step();
  }
  EXPECT_EQ(HeapAllocations() - before, 0);
  EXPECT_EQ(plant.FailureReason(), "");
}

}  // namespace
}  // namespace eodbench
