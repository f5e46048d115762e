// Rendering never changes a run: the same trace (so the same metrics) with and without
// pictures drawn in between, and the caller's model untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "bench/io/csv.h"
#include "bench/metrics/trace_metrics.h"
#include "bench/render/arm_renderer.h"
#include "bench/render/run_pictures.h"
#include "tests/render/render_test_support.h"

namespace eodbench {
namespace {

TEST(NoSideEffects, TraceAndMetricsAreIdenticalWithAndWithoutRendering) {
  const Scenario scenario = testing::ShortScenario(1.0, 10.0);
  const ModelPtr model = LoadModel(scenario.model);
  const std::string before = TraceCsv(testing::RunReplay(scenario, *model).trace, "replay");

  {
    const RunResult run = testing::RunReplay(scenario, *model);
    ArmRenderer renderer(*model, testing::Sized(160, 120));
    const std::filesystem::path dir = testing::FreshFolder("side_effects");
    WriteRunFrames(renderer, run.trace, {"short", "replay"}, 5.0, {.folder = dir});
    const std::vector<double> times = {0.0, 0.5, 1.0};
    RunSequence(renderer, run.trace, {"short", "replay"}, times);
    // Render while a second run is simulated: the model is shared read-only.
    const std::string during = TraceCsv(testing::RunReplay(scenario, *model).trace, "replay");
    EXPECT_EQ(during, before);
    std::filesystem::remove_all(dir);
  }
  const std::string after = TraceCsv(testing::RunReplay(scenario, *model).trace, "replay");
  EXPECT_EQ(after, before);

  const TraceMetrics m_before = ComputeTraceMetrics(CsvTable::Parse(before, "before"), "before");
  const TraceMetrics m_after = ComputeTraceMetrics(CsvTable::Parse(after, "after"), "after");
  ASSERT_EQ(m_before.joints.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(m_before.joints[j].tracking.rmse, m_after.joints[j].tracking.rmse);
    EXPECT_EQ(m_before.joints[j].tracking.iae, m_after.joints[j].tracking.iae);
  }
}

TEST(NoSideEffects, TheCallersModelIsNotModified) {
  const ModelPtr model = LoadModel(testing::ModelPath());
  const ModelPtr reference = CopyModel(*model);
  {
    ArmRenderer renderer(*model, testing::Sized(200, 100));
    renderer.RenderFrame(Vec3(1, 2, 1), Vec3(1.1, 2.1, 0.9), {});
  }
  EXPECT_EQ(model->vis.global.offwidth, reference->vis.global.offwidth);
  EXPECT_EQ(model->vis.global.offheight, reference->vis.global.offheight);
  for (int g = 0; g < model->ngeom; ++g) {
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(model->geom_size[3 * g + k], reference->geom_size[3 * g + k]);
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(model->geom_rgba[4 * g + k], reference->geom_rgba[4 * g + k]);
  }
}

}  // namespace
}  // namespace eodbench
