#include "bench/report/tables.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/catalog/control_laws.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/metrics/metric_table.h"
#include "bench/report/tables_markdown.h"
#include "bench/report/thresholds.h"
#include "bench/runner/experiment.h"
#include "bench/scenario/scenario.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

using nlohmann::json;

TablesOptions PaperOptions(int jobs) {
  TablesOptions options;
  TablesSection section{"paper", SectionKind::kPaper, {}};
  for (const char* name : {"exp1", "exp2", "exp3"})
    section.scenarios.push_back(testing::ScenarioPath(name));
  options.sections = {section};
  options.controllers = ClosedLoopLawNames();
  options.jobs = jobs;
  return options;
}

PaperTables Paper() { return ReadPaperTables(testing::SourceDir() / "reports/paper.json"); }

// PaperOptions' scenarios cut short, prepared for BuildTables: exp1 to 3 s, exp2 and exp3 to 4 s
// with their steps at a fifth of their times (every step still taken).
std::vector<PreparedScenario> ShortPaperScenarios() {
  std::vector<PreparedScenario> prepared;
  for (const char* name : {"exp1", "exp2", "exp3"}) {
    const std::filesystem::path path = testing::ScenarioPath(name);
    json d = ReadJsonFile(path);
    const bool steps = d["reference"]["type"] == "steps";
    const double duration = steps ? 4.0 : 3.0;
    if (steps) {
      for (json& step : d["reference"]["table"]) {
        step["t"] = step["t"].get<double>() * duration / d["duration"].get<double>();
      }
    }
    d["duration"] = duration;
    prepared.push_back(PrepareScenario(ParseScenario(d, path.string(), path.parent_path())));
  }
  return prepared;
}

TEST(Tables, OneAndTwoJobsGiveIdenticalResults) {
  const Tables one = BuildTables(PaperOptions(1), Paper(), ShortPaperScenarios());
  const Tables two = BuildTables(PaperOptions(2), Paper(), ShortPaperScenarios());
  EXPECT_EQ(TablesJson(one).dump(), TablesJson(two).dump());
  EXPECT_EQ(TablesMarkdown(one), TablesMarkdown(two));
}

TEST(Tables, PaperNumbersSatisfyThePapersOwnClaims) {
  // Sanity of the claim evaluator and of the typed-in tables: on the paper's own numbers
  // every claim of its section VI must hold.
  const std::vector<ClaimVerdict> claims = EvaluateClaims(PaperClaims(), PaperScores(Paper()));
  ASSERT_EQ(claims.size(), PaperClaims().size());
  for (const ClaimVerdict& c : claims) EXPECT_EQ(c.holds, true) << c.id << ": " << c.evidence;
}

TEST(Tables, PaperIaeIsSqrtTenTimesRmseInAllButOnePair) {
  Tables only_the_note;
  only_the_note.paper_iae_note = MakePaperIaeNote(Paper());
  const json tables = {{"paper_iae_note", TablesJson(only_the_note)["paper_iae_note"]}};
  EXPECT_EQ(tables["paper_iae_note"]["pairs"], 27);
  EXPECT_EQ(tables["paper_iae_note"]["iae_equals_sqrt10_rmse"], 26);
  ASSERT_EQ(tables["paper_iae_note"]["exceptions"].size(), 1u);
  EXPECT_EQ(tables["paper_iae_note"]["exceptions"][0]["experiment"], "exp2");
  EXPECT_EQ(tables["paper_iae_note"]["exceptions"][0]["controller"], "abftsmc");
  EXPECT_EQ(tables["paper_iae_note"]["exceptions"][0]["joint"], 1);
}

json FakeTables(double rmse, const json& settling, double limit_cycle = 0.5) {
  const auto joint = [&](int j, double r, const json& t, const json& steady) {
    return json{{"joint", j},
                {"rmse", r},
                {"iae", 3.0},
                {"settling_time", t},
                {"steady_rmse", steady},
                {"limit_cycle", j == 1 ? limit_cycle : 0.5}};
  };
  return {{"experiments",
           {{"exp1",
             {{"pid",
               {{"status", "ok"},
                {"joints",
                 {joint(1, rmse, settling, 0.2), joint(2, 1.0, 1.0, 0.2),
                  joint(3, 1.0, nullptr, nullptr)}}}}}}}}};
}

TEST(Thresholds, RuleIsMeasuredTimesOnePointZeroFivePlusFloor) {
  const json t = MakeThresholds(FakeTables(2.0, 1.0), ThresholdRule{});
  EXPECT_DOUBLE_EQ(t["thresholds"]["exp1"]["pid"]["q1"]["rmse"].get<double>(), 2.0 * 1.05 + 0.01);
  EXPECT_DOUBLE_EQ(t["thresholds"]["exp1"]["pid"]["q1"]["iae"].get<double>(), 3.0 * 1.05 + 0.05);
  EXPECT_DOUBLE_EQ(t["thresholds"]["exp1"]["pid"]["q1"]["settling_time"].get<double>(),
                   1.0 * 1.05 + 0.05);
  EXPECT_DOUBLE_EQ(t["thresholds"]["exp1"]["pid"]["q1"]["steady_rmse"].get<double>(),
                   0.2 * 1.05 + 0.01);
  EXPECT_DOUBLE_EQ(t["thresholds"]["exp1"]["pid"]["q1"]["limit_cycle"].get<double>(),
                   0.5 * 1.05 + 0.01);
  EXPECT_FALSE(t["thresholds"]["exp1"]["pid"]["q3"].contains("settling_time"));
  EXPECT_FALSE(t["thresholds"]["exp1"]["pid"]["q3"].contains("steady_rmse"));
}

// The metric table says which metrics are gated; the rule has a floor for each, and none for
// the others.
TEST(Thresholds, EveryGatedMetricHasItsFloor) {
  const ThresholdRule rule{0.05, 1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(rule.Floor(Metric::kRmse), 1.0);
  EXPECT_EQ(rule.Floor(Metric::kIae), 2.0);
  EXPECT_EQ(rule.Floor(Metric::kSettlingTime), 3.0);
  EXPECT_EQ(rule.Floor(Metric::kSteadyRmse), 4.0);
  EXPECT_EQ(rule.Floor(Metric::kLimitCycle), 4.0);
  for (const MetricInfo& info : Metrics()) {
    if (info.gated) {
      EXPECT_NO_THROW(rule.Floor(info.metric)) << info.key;
    } else {
      EXPECT_THROW(rule.Floor(info.metric), std::logic_error) << info.key;
    }
  }
}

TEST(Thresholds, CheckPassesOnItsOwnResultsAndFailsOnWorseOnes) {
  const json thresholds = MakeThresholds(FakeTables(2.0, 1.0), ThresholdRule{});
  EXPECT_TRUE(CheckThresholds(thresholds, FakeTables(2.0, 1.0), "t.json").empty());
  EXPECT_TRUE(CheckThresholds(thresholds, FakeTables(2.1, 1.0), "t.json").empty());  // within 5 %
  const auto worse = CheckThresholds(thresholds, FakeTables(2.2, 1.0), "t.json");
  ASSERT_EQ(worse.size(), 1u);
  EXPECT_NE(worse[0].find("exp1 pid q1 rmse 2.2 > 2.11"), std::string::npos) << worse[0];
  const auto hunting = CheckThresholds(thresholds, FakeTables(2.0, 1.0, 0.6), "t.json");
  ASSERT_EQ(hunting.size(), 1u);
  EXPECT_NE(hunting[0].find("exp1 pid q1 limit_cycle 0.6 > 0.535"), std::string::npos)
      << hunting[0];
  const auto unsettled = CheckThresholds(thresholds, FakeTables(2.0, nullptr), "t.json");
  ASSERT_EQ(unsettled.size(), 1u);
  EXPECT_NE(unsettled[0].find("never settled"), std::string::npos);
  json diverged = FakeTables(2.0, 1.0);
  diverged["experiments"]["exp1"]["pid"]["status"] = "diverged";
  EXPECT_EQ(CheckThresholds(thresholds, diverged, "t.json").size(), 1u);
}

TEST(Tables, SectionsJudgeTheirOwnClaimsOnTheirOwnScenarios) {
  // The real-arm scenarios stand for the paper's experiments through their "paper" key; the
  // precision scenarios stand for none and are judged by the precision claims, by name.
  TablesOptions options;
  options.sections = {
      {"real arm", SectionKind::kPaper, {testing::SourceDir() / "scenarios/real-arm/exp1.json"}},
      {"precision",
       SectionKind::kPrecision,
       {testing::SourceDir() / "scenarios/precision/knocks.json"}}};
  options.controllers = {"pid", "rcsmc", "abftsmc"};
  options.jobs = 2;
  const Tables tables = BuildTables(options, Paper());
  ASSERT_EQ(tables.scenarios, (std::vector<std::string>{"real-arm-exp1", "precision-knocks"}));
  EXPECT_EQ(tables.papers, (std::vector<std::string>{"exp1", ""}));
  ASSERT_EQ(tables.sections.size(), 2u);
  EXPECT_EQ(tables.sections[0].claims.size(), PaperClaims().size());
  EXPECT_EQ(tables.sections[1].claims.size(), PrecisionClaims().size());
  // exp1's claims have a verdict from real-arm-exp1.
  const auto settling =
      std::find_if(tables.sections[0].claims.begin(), tables.sections[0].claims.end(),
                   [](const ClaimVerdict& v) { return v.id == "exp1-settling"; });
  ASSERT_NE(settling, tables.sections[0].claims.end());
  EXPECT_TRUE(settling->holds.has_value()) << settling->evidence;
  // The knock claims are judged on precision-knocks, the others (no scenario) are n/a.
  for (const ClaimVerdict& v : tables.sections[1].claims) {
    EXPECT_EQ(v.holds.has_value(), v.id.rfind("knocks-", 0) == 0) << v.id << ": " << v.evidence;
  }
  const json out = TablesJson(tables);
  EXPECT_EQ(out["paper_of"]["real-arm-exp1"], "exp1");
  EXPECT_TRUE(out["paper_of"]["precision-knocks"].is_null());
  EXPECT_EQ(out["sections"][1]["kind"], "precision");
  const std::string md = TablesMarkdown(tables);
  EXPECT_NE(md.find("Beside the paper's exp1: Table 4"), std::string::npos);
  EXPECT_NE(md.find("| PID | q2 | 3.00–3.20 |"), std::string::npos) << md;
}

TEST(Tables, TwoScenariosOfOneNameAreRefusedBeforeAnythingRuns) {
  TablesOptions options;
  options.sections = {{"twice",
                       SectionKind::kPaper,
                       {testing::ScenarioPath("exp1"), testing::ScenarioPath("exp1")}}};
  options.controllers = {"pid"};
  EXPECT_THROW(BuildTables(options, Paper()), InputError);
}

}  // namespace
}  // namespace eodbench
