// Every closed-loop law of the catalog on the MuJoCo plant (bench/runner).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "bench/runner/experiment.h"
#include "bench/runner/run_report.h"
#include "controllers/abftsmc/abftsmc.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<std::string> LawNames() { return ClosedLoopLawNames(); }

// A 10 degree step on every joint from rest, ideal sensors, no payload.
PreparedScenario StepScenario() {
  const nlohmann::json json = {
      {"model", (testing::SourceDir() / "models/eod3.xml").string()},
      {"duration", 8.0},
      {"initial_pose", {90, 120, 90}},
      {"sensors", "ideal"},
      {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {100, 130, 100}}}}}}}};
  return PrepareScenario(ParseScenario(json, "step10.json", testing::SourceDir()));
}

class ClosedLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(ClosedLoop, TenDegreeStepOnEveryJointSettlesWithinQuarterDegreeAndHolds) {
  const PreparedScenario prepared = StepScenario();
  const ExperimentRun run = RunExperiment(prepared, GetParam());
  ASSERT_EQ(run.result.status, RunStatus::kOk) << run.result.failure_reason;
  const Trace& trace = run.result.trace;
  // Held: the last 2 s entirely inside +-0.25 deg.
  for (size_t r = 0; r < trace.rows(); ++r) {
    if (trace.t[r] < 6.0) continue;
    for (int i = 0; i < kJoints; ++i) {
      ASSERT_LE(std::abs(trace.qd[r][i] - trace.q[r][i]), 0.25 * kDeg)
          << GetParam() << " q" << i + 1 << " at t = " << trace.t[r];
    }
  }
}

TEST_P(ClosedLoop, SameScenarioTwiceGivesTheSameTraceBitForBit) {
  const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp3"));
  const ExperimentRun a = RunExperiment(prepared, GetParam());
  const ExperimentRun b = RunExperiment(prepared, GetParam());
  EXPECT_EQ(TraceCsv(a.result.trace, GetParam()), TraceCsv(b.result.trace, GetParam()));
  EXPECT_EQ(a.report["metrics"].dump(), b.report["metrics"].dump());
}

INSTANTIATE_TEST_SUITE_P(Registry, ClosedLoop, ::testing::ValuesIn(LawNames()),
                         [](const auto& info) { return info.param; });

TEST(Abftsmc, AdaptiveGainsStayInsideTheirProjectionBoundsOnEveryExperiment) {
  const AbftsmcParameters p;  // the defaults the runs use
  const double lo = p.gain_min_factor, hi = p.gain_max_factor;
  const std::vector<std::pair<std::string, Vec3>> gains = {
      {"alpha_hat", p.alpha0}, {"beta_hat", p.beta0}, {"eta_hat", p.eta0}, {"k_hat", p.k0}};
  for (const char* name : {"exp1", "exp2", "exp3"}) {
    const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath(name));
    const ExperimentRun run = RunExperiment(prepared, "abftsmc");
    ASSERT_EQ(run.result.status, RunStatus::kOk);
    const Trace& trace = run.result.trace;
    const size_t n = trace.signal_names.size();
    int checked = 0;
    std::set<std::string> moved;
    for (const auto& [signal, g0] : gains) {
      for (int i = 0; i < kJoints; ++i) {
        const std::string column = signal + std::to_string(i + 1);
        const auto it = std::find(trace.signal_names.begin(), trace.signal_names.end(), column);
        ASSERT_NE(it, trace.signal_names.end()) << column;
        const size_t c = it - trace.signal_names.begin();
        for (size_t r = 0; r < trace.rows(); ++r) {
          const double g = trace.signals[r * n + c];
          ASSERT_GE(g, lo * g0[i] - 1e-12) << name << " " << column;
          ASSERT_LE(g, hi * g0[i] + 1e-12) << name << " " << column;
          if (g != g0[i]) moved.insert(column);
        }
        ++checked;
      }
    }
    EXPECT_EQ(checked, 12);
    EXPECT_FALSE(moved.empty()) << name << ": the adaptive laws never moved a gain";
  }
}

}  // namespace
}  // namespace eodbench

namespace eodbench {
namespace {

// On the MuJoCo plant, holding still against the unknown 10 kg payload: q'' = 0, so the
// plant's true lumped disturbance f in q'' = f + b0 u is exactly -b0 u. The ESO's estimate z3
// must converge to it (RCSMC's signal eso_disturbance<i>).
TEST(Rcsmc, ObserverConvergesToTheConstantDisturbanceOfAHeldPayload) {
  const nlohmann::json json = {
      {"model", (testing::SourceDir() / "models/eod3.xml").string()},
      {"duration", 6.0},
      {"initial_pose", {100, 130, 100}},
      {"payload_mass", 10.0},
      {"sensors", "ideal"},
      {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {100, 130, 100}}}}}}}};
  // PrepareScenario leaves the payload out of the controllers' model: it is unknown.
  const PreparedScenario prepared =
      PrepareScenario(ParseScenario(json, "hold.json", testing::SourceDir()));
  const ExperimentRun run = RunExperiment(prepared, "rcsmc");
  ASSERT_EQ(run.result.status, RunStatus::kOk);
  const Trace& trace = run.result.trace;
  const size_t n = trace.signal_names.size();
  const size_t last = trace.rows() - 2;  // the last row carries no new sample
  const Vec3 q = trace.q[last];
  const Vec3 b0 = prepared.nominal->VoltageMassMatrix(q).diagonal().cwiseInverse();
  const Vec3 u = run.result.sample_u.back();
  for (int i = 1; i < kJoints; ++i) {  // q2, q3 carry the payload's weight; q1 carries none
    const std::string name = "eso_disturbance" + std::to_string(i + 1);
    const auto it = std::find(trace.signal_names.begin(), trace.signal_names.end(), name);
    ASSERT_NE(it, trace.signal_names.end());
    const double z3 = trace.signals[last * n + (it - trace.signal_names.begin())];
    const double f = -b0[i] * u[i];
    EXPECT_GT(std::abs(f), 0.1) << name << ": the payload should need a holding voltage";
    EXPECT_NEAR(z3, f, 0.02 * std::abs(f)) << name;
  }
}

}  // namespace
}  // namespace eodbench
