// The trace CSV (TraceCsv, docs/formats.md): its header, with each controller signal named
// `<law>.<signal>[<unit>]`, and what its `sample` column marks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bench/io/csv.h"
#include "bench/runner/prepared_scenario.h"
#include "bench/runner/run_plan.h"
#include "bench/runner/simulation.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

struct ShortRun {
  Scenario scenario;
  RunResult result;
  std::string csv;
};

// `law` for 0.1 s of exp2 (the physics at 1 ms, the controller at 10 ms).
ShortRun RunFor(const std::string& law) {
  PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp2"));
  prepared.scenario.duration = 0.1;
  const RunPlan plan = MakeRunPlan(prepared, {.law = law, .csv_trace = true});
  ShortRun run{prepared.scenario,
               Simulate(prepared.scenario, prepared.PlantModel(), *plan.controller)};
  run.csv = TraceCsv(run.result.trace, law);
  return run;
}

TEST(TraceCsv, NamesEachSignalColumnLawDotSignalWithItsUnitInBrackets) {
  const ShortRun run = RunFor("abftsmc");
  const std::string header = run.csv.substr(0, run.csv.find('\n'));
  std::string expected =
      "t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3,dq1,dq2,dq3,qm1,qm2,qm3,dqm1,dqm2,dqm3,sample";
  for (const auto& [name, unit] :
       {std::pair{"error", "rad"}, std::pair{"s", "rad/s"}, std::pair{"alpha_hat", "1/s"},
        std::pair{"beta_hat", "rad^(1-delta)/s"}, std::pair{"eta_hat", "1/s"},
        std::pair{"k_hat", "rad/s^2"}, std::pair{"theta", "1"}}) {
    for (int j = 1; j <= 3; ++j) {
      expected += std::string(",abftsmc.") + name + std::to_string(j) + "[" + unit + "]";
    }
  }
  EXPECT_EQ(header, expected);
  EXPECT_EQ(TraceSignalColumn("pid", "pid_integral2", "V"), "pid.pid_integral2[V]");
}

// `sample` is 1 exactly on the rows where the controller read the sensors and issued a new
// voltage: t = k Ts for every row but the last (t = duration, after the last hold began).
// u, qm, dqm and the signals change only there and are held on the rows between.
TEST(TraceCsv, SampleMarksTheRowsWhereTheControllerRan) {
  const ShortRun run = RunFor("pid");
  const CsvTable table = CsvTable::Parse(run.csv, "trace.csv");
  const std::vector<double>& t = table.Column("t");
  const std::vector<double>& sample = table.Column("sample");
  ASSERT_EQ(table.rows(), 101u);  // 0, 1 ms, ..., 100 ms
  size_t samples = 0;
  for (size_t r = 0; r < table.rows(); ++r) {
    const bool on_grid = r % 10 == 0 && r + 1 < table.rows();
    EXPECT_EQ(sample[r], on_grid ? 1.0 : 0.0) << "row " << r << ", t = " << t[r];
    samples += sample[r] == 1.0;
    if (sample[r] == 1.0 || r == 0) continue;
    for (const char* column :
         {"u1", "u2", "u3", "qm2", "dqm3", "pid.pid_integral1[V]", "pid.u_unclamped3[V]"}) {
      EXPECT_EQ(table.Column(column)[r], table.Column(column)[r - 1]) << column << " row " << r;
    }
  }
  EXPECT_EQ(samples, run.result.sample_t.size());
  EXPECT_EQ(samples, 10u);
  // The voltage on a sample row is the one applied from that row on.
  for (size_t k = 0; k < run.result.sample_u.size(); ++k) {
    EXPECT_EQ(table.Column("u2")[10 * k], run.result.sample_u[k][1]) << "sample " << k;
  }
}

}  // namespace
}  // namespace eodbench
