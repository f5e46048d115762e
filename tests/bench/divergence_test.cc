// A run that goes wrong stops cleanly with "diverged", the time and the reason; no NaN or
// Infinity reaches any output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bench/report/tables.h"
#include "bench/report/tables_markdown.h"
#include "bench/runner/experiment.h"
#include "bench/runner/run_report.h"
#include "tests/bench/failing_controller.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

using testing::FailingController;

TEST(Divergence, NonFiniteCommandStopsTheRunWithTimeAndReason) {
  const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp2"));
  FailingController controller(1.5, std::numeric_limits<double>::quiet_NaN());
  const RunResult result = Simulate(prepared.scenario, *prepared.model, controller);
  EXPECT_EQ(result.status, RunStatus::kDiverged);
  EXPECT_DOUBLE_EQ(result.failure_time, 1.5);
  EXPECT_NE(result.failure_reason.find("non-finite voltage"), std::string::npos);
  ASSERT_FALSE(result.trace.t.empty());
  EXPECT_LT(result.trace.t.back(), 1.5);
  EXPECT_GT(result.trace.t.back(), 1.49);

  const RunPlan built{.name = "failing"};
  const auto metrics = ComputeRunMetrics(result, prepared.voltage_limit);
  EXPECT_TRUE(metrics.empty());
  const nlohmann::json report =
      RunReport(prepared.scenario, built, result, metrics, nlohmann::json::object());
  EXPECT_EQ(report["status"], "diverged");
  EXPECT_DOUBLE_EQ(report["failure"]["time"].get<double>(), 1.5);
  EXPECT_TRUE(report["metrics"].is_null());
  const std::string text = report.dump();
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find(":nan"), std::string::npos);  // "provenance" holds the letters too
  EXPECT_EQ(text.find(":inf"), std::string::npos);
  const std::string csv = TraceCsv(result.trace, "failing");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(csv.find("inf"), std::string::npos);
}

TEST(Divergence, NonFiniteInternalSignalIsReportedEvenWithFiniteVolts) {
  const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp2"));
  FailingController controller(2.0, 3.0);  // finite volts, infinite signal from t = 2
  const RunResult result = Simulate(prepared.scenario, *prepared.model, controller);
  EXPECT_EQ(result.status, RunStatus::kDiverged);
  EXPECT_DOUBLE_EQ(result.failure_time, 2.0);
  EXPECT_NE(result.failure_reason.find("probe"), std::string::npos);
  EXPECT_EQ(TraceCsv(result.trace, "failing").find("inf"), std::string::npos);
}

TEST(Divergence, TablesShowADivergedRun) {
  Tables tables;
  tables.scenarios = {"exp2"};
  tables.papers = {"exp2"};
  tables.descriptions = {""};
  tables.controllers = {"pid"};
  TableRun run;
  run.scenario = "exp2";
  run.controller = "pid";
  run.status = RunStatus::kDiverged;
  run.failure_time = 1.5;
  run.failure_reason = "MuJoCo: bad joint acceleration";
  tables.runs = {run};
  SectionResult section{"paper", SectionKind::kPaper, {0}, {}, {}};
  section.claims = EvaluateClaims(PaperClaims(), RunScores(tables, section.scenarios, true));
  section.claims_on_paper = section.claims;
  tables.sections = {section};
  const std::string md = TablesMarkdown(tables);
  EXPECT_NE(md.find("| PID | diverged"), std::string::npos) << md;
  EXPECT_NE(md.find("diverged at t = 1.500 s: MuJoCo: bad joint acceleration"), std::string::npos);
  for (const ClaimVerdict& claim : tables.sections[0].claims) EXPECT_FALSE(claim.holds.has_value());
  const nlohmann::json json = TablesJson(tables);
  EXPECT_EQ(json["experiments"]["exp2"]["pid"]["status"], "diverged");
  EXPECT_TRUE(json["experiments"]["exp2"]["pid"]["joints"].is_null());
}

}  // namespace
}  // namespace eodbench
