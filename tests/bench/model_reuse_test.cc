// What a campaign does to run fast changes no result: the metrics-only trace
// (TraceDetail::kMetrics) scores a run exactly as the full trace does, and a backlash model
// made from a per-worker template (BacklashTemplate, ModelCache) is the model a fresh
// BuildBacklashModel compiles, byte for byte; and the trace CSV refuses (aborts on) a
// metrics-only trace.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench/catalog/control_laws.h"
#include "bench/metrics/metrics_json.h"
#include "bench/plant/plant_model.h"
#include "bench/runner/experiment.h"
#include "bench/runner/model_cache.h"
#include "bench/runner/run_report.h"
#include "tests/bench/failing_controller.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Two compiled models are the same model: same sizes, options and every array byte.
void ExpectSameModel(const mjModel& a, const mjModel& b) {
  ASSERT_EQ(a.nq, b.nq);
  ASSERT_EQ(a.nv, b.nv);
  ASSERT_EQ(a.njnt, b.njnt);
  ASSERT_EQ(a.nbuffer, b.nbuffer);
  EXPECT_EQ(std::memcmp(a.buffer, b.buffer, static_cast<size_t>(a.nbuffer)), 0);
  EXPECT_EQ(a.opt.timestep, b.opt.timestep);
  EXPECT_EQ(a.opt.integrator, b.opt.integrator);
  EXPECT_EQ(std::memcmp(&a.stat, &b.stat, sizeof(a.stat)), 0);
  for (int k = 0; k < 2 * a.njnt; ++k) EXPECT_EQ(a.jnt_range[k], b.jnt_range[k]) << k;
}

TEST(BacklashTemplate, MakesWhatAFreshBuildCompilesForAnyPlay) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> play_deg(0.05, 10.0);
  const std::vector<BacklashShape> shapes = {
      {true, true, true}, {true, false, true}, {false, true, false}};
  for (const BacklashShape& shape : shapes) {
    const BacklashTemplate model_template(testing::ModelPath(), shape);
    for (int trial = 0; trial < 6; ++trial) {
      Vec3 play = Vec3::Zero();
      for (int i = 0; i < kJoints; ++i) play[i] = shape[i] ? play_deg(random) * kDeg : 0.0;
      SCOPED_TRACE(::testing::Message() << "play (deg) " << play.transpose() / kDeg);
      const ModelPtr fresh = BuildBacklashModel(testing::ModelPath(), play);
      const ModelPtr reused = model_template.Make(play);
      ExpectSameModel(*fresh, *reused);
    }
  }
}

TEST(BacklashTemplate, RefusesAPlayOfAnotherShape) {
  const BacklashTemplate model_template(testing::ModelPath(), {true, true, true});
  EXPECT_THROW(model_template.Make(Vec3(kDeg, 0.0, kDeg)), std::invalid_argument);
}

TEST(ModelCache, CompilesEachModelAndEachBacklashShapeOnce) {
  ModelCache cache;
  const mjModel& rigid = cache.Rigid(testing::ModelPath());
  EXPECT_EQ(&cache.Rigid(testing::ModelPath()), &rigid);
  cache.Backlash(testing::ModelPath(), Vec3::Constant(1.0 * kDeg));
  cache.Backlash(testing::ModelPath(), Vec3::Constant(2.5 * kDeg));
  cache.Backlash(testing::ModelPath(), Vec3(0.7, 1.1, 2.9) * kDeg);
  EXPECT_EQ(cache.compiled(), 2);
  cache.Backlash(testing::ModelPath(), Vec3(0.0, 1.1, 2.9) * kDeg);
  EXPECT_EQ(cache.compiled(), 3);
}

std::string MetricsText(const std::vector<JointMetrics>& metrics) {
  return nlohmann::json(metrics).dump();
}

// The real arm with a given play, run with `law` through PrepareScenario(scenario, cache) or
// a fresh PrepareScenario; the metrics as JSON text (every digit).
std::string RealArmMetrics(double play_deg, const std::string& law, ModelCache* cache,
                           TraceDetail detail = TraceDetail::kMetrics) {
  Scenario scenario = ReadScenario(testing::SourceDir() / "scenarios/real-arm/exp2.json");
  scenario.plant.backlash_deg = Vec3(play_deg, 0.5 * play_deg, 2.0 * play_deg);
  scenario.duration = 6.0;
  const PreparedScenario prepared =
      cache != nullptr ? PrepareScenario(scenario, cache) : PrepareScenario(scenario);
  const RunPlan built = MakeRunPlan(prepared, {.law = law});
  std::vector<JointMetrics> metrics;
  const RunResult result = SimulateAndScore(prepared, *built.controller, &metrics, detail);
  EXPECT_EQ(result.status, RunStatus::kOk) << result.failure_reason;
  return MetricsText(metrics);
}

TEST(ModelCache, RunsOnReusedBacklashModelsScoreAsOnFreshOnes) {
  ModelCache cache;
  for (double play : {1.0, 2.7, 0.6}) {  // one template, three plays in a row
    SCOPED_TRACE(play);
    EXPECT_EQ(RealArmMetrics(play, "pid", &cache), RealArmMetrics(play, "pid", nullptr));
  }
  EXPECT_EQ(cache.compiled(), 2);
}

TEST(TraceDetail, MetricsOnlyScoresEveryLawAsTheFullTrace) {
  for (const char* scenario : {"exp2", "real-arm/exp2"}) {
    const PreparedScenario prepared =
        PrepareScenario(testing::SourceDir() / "scenarios" / (std::string(scenario) + ".json"));
    for (const char* law : {"pid", "rcsmc", "abftsmc"}) {
      SCOPED_TRACE(std::string(scenario) + " " + law);
      std::vector<JointMetrics> full_metrics, lean_metrics;
      const RunPlan a = MakeRunPlan(prepared, {.law = law});
      const RunResult full =
          SimulateAndScore(prepared, *a.controller, &full_metrics, TraceDetail::kFull);
      const RunPlan b = MakeRunPlan(prepared, {.law = law});
      const RunResult lean =
          SimulateAndScore(prepared, *b.controller, &lean_metrics, TraceDetail::kMetrics);
      EXPECT_EQ(full.status, lean.status);
      EXPECT_EQ(MetricsText(full_metrics), MetricsText(lean_metrics));
      EXPECT_FALSE(full_metrics.empty());
      EXPECT_EQ(lean.trace.rows(), full.trace.rows());
      EXPECT_TRUE(lean.trace.u.empty());
      EXPECT_TRUE(lean.trace.signals.empty());
    }
  }
}

using testing::FailingController;

TEST(TraceDetail, MetricsOnlyReportsADivergenceAsTheFullTrace) {
  const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp2"));
  for (double bad : {3.0, std::numeric_limits<double>::quiet_NaN()}) {
    SCOPED_TRACE(bad);
    FailingController a(2.0, bad), b(2.0, bad);
    const RunResult full = Simulate(prepared.scenario, *prepared.model, a, TraceDetail::kFull);
    const RunResult lean = Simulate(prepared.scenario, *prepared.model, b, TraceDetail::kMetrics);
    EXPECT_EQ(full.status, RunStatus::kDiverged);
    EXPECT_EQ(lean.status, full.status);
    EXPECT_EQ(lean.failure_time, full.failure_time);
    EXPECT_EQ(lean.failure_reason, full.failure_reason);
  }
}

// A metrics-only trace has no voltages, rates or signals to write: TraceCsv of one is a bug in
// the caller, and aborts saying so instead of reading past the end of its empty columns.
TEST(TraceDetailDeathTest, TraceCsvOfAMetricsOnlyTraceAborts) {
  const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp2"));
  FailingController a(10.0, 0.0), b(10.0, 0.0);
  Scenario scenario = prepared.scenario;
  scenario.duration = 0.01;
  const RunResult full = Simulate(scenario, *prepared.model, a, TraceDetail::kFull);
  const RunResult lean = Simulate(scenario, *prepared.model, b, TraceDetail::kMetrics);
  ASSERT_GT(lean.trace.rows(), 1u);
  EXPECT_TRUE(full.trace.HasEveryColumn());
  EXPECT_FALSE(lean.trace.HasEveryColumn());
  EXPECT_FALSE(TraceCsv(full.trace, "failing").empty());
  EXPECT_DEATH(TraceCsv(lean.trace, "failing"),
               "internal error \\(a bug\\): bench/runner/simulation.cc:[0-9]+: "
               "'trace.HasEveryColumn\\(\\)' failed: TraceCsv needs a TraceDetail::kFull trace; "
               "this one has 11 rows but 0 voltages");
}

}  // namespace
}  // namespace eodbench
