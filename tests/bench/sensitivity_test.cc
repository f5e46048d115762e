// The sensitivity study (bench/sensitivity/): stripping gives the ideal plant, an effect moves
// what it should, the result does not depend on the thread count, rankings as defined.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <variant>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/plant/effect_table.h"
#include "bench/runner/experiment.h"
#include "bench/sensitivity/effects.h"
#include "bench/sensitivity/report.h"
#include "bench/sensitivity/study.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

using testing::ScenarioPath;
namespace fs = std::filesystem;

// scenarios/<name>.json cut to its first `duration` seconds (the steps from then on dropped),
// written into `dir` under its own file name, its model path made absolute.
fs::path CutScenario(const char* name, double duration, const fs::path& dir) {
  nlohmann::json d = ReadJsonFile(ScenarioPath(name));
  d["duration"] = duration;
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& step : d["reference"]["table"]) {
    if (step["t"].get<double>() < duration) steps.push_back(step);
  }
  d["reference"]["table"] = steps;
  d["model"] = testing::ModelPath().string();
  const fs::path file = dir / ScenarioPath(name).filename();
  std::ofstream(file) << d.dump(2);
  return file;
}

EffectLevels Levels(std::string_view key) {
  return PriorLevels(EffectOrThrow(key, "test", "effect").effect);
}

// Every setting of the effect table, and what stays beside it, bit for bit.
void ExpectSameEffects(const Scenario& a, const Scenario& b) {
  for (const EffectEntry& e : Effects()) {
    EXPECT_EQ(EffectValue(e.effect, a.plant, a.sensors), EffectValue(e.effect, b.plant, b.sensors))
        << e.key;
  }
  EXPECT_EQ(a.plant.disturbances.size(), b.plant.disturbances.size());
  EXPECT_EQ(a.plant.payload_attach_at, b.plant.payload_attach_at);
  EXPECT_EQ(a.payload_mass, b.payload_mass);
  EXPECT_EQ(a.sensors.encoder_bits, b.sensors.encoder_bits);
  EXPECT_EQ(a.sensors.noise_std_deg, b.sensors.noise_std_deg);
}

// The typed strip is the scenario file without its "plant" object and its latency.
TEST(SensitivityEffects, StripRemovesThePlantAndTheLatencyAndKeepsTheTask) {
  const fs::path path = ScenarioPath("precision/knocks");
  // With a latency, whatever the default arm's is, so that the strip has one to remove.
  nlohmann::json with_latency = ReadJsonFile(path);
  with_latency["sensors"]["latency_samples"] = 2;
  const Scenario source = ParseScenario(with_latency, path.string(), path.parent_path());
  ASSERT_TRUE(source.plant.HasBacklash());
  ASSERT_GT(source.sensors.latency_samples, 0);
  const Scenario stripped = StripEffects(source);
  EXPECT_FALSE(stripped.plant.HasBacklash());
  EXPECT_FALSE(stripped.plant.HasWormGear());
  EXPECT_EQ(stripped.sensors.latency_samples, 0);
  EXPECT_EQ(stripped.plant.disturbances.size(), 4u);
  nlohmann::json document = ReadJsonFile(path);
  document.erase("plant");
  document["sensors"].erase("latency_samples");
  ExpectSameEffects(stripped, ParseScenario(document, "knocks", path.parent_path()));
}

// An effect written through the table is what a scenario file with that key on every joint
// reads as.
TEST(SensitivityEffects, EachEffectSetsItsOwnKeyOnEveryJoint) {
  const fs::path path = ScenarioPath("real-arm/exp2");
  const Scenario base = StripEffects(ReadScenario(path));
  EXPECT_EQ(WithEffect(base, Effect::kBacklashDeg, 3.0).plant.backlash_deg, Vec3::Constant(3.0));
  const Scenario latency = WithEffect(base, Effect::kLatencySamples, 2.0);
  EXPECT_EQ(latency.sensors.latency_samples, 2);
  EXPECT_FALSE(latency.plant.HasBacklash());
  nlohmann::json stripped = ReadJsonFile(path);
  stripped.erase("plant");
  stripped["sensors"].erase("latency_samples");
  for (const EffectEntry& e : Effects()) {
    for (const double level : {e.prior.min, e.prior.max}) {
      nlohmann::json document = stripped;
      document[std::string(EffectSectionKey(e.section))][std::string(e.key)] =
          e.whole() ? nlohmann::json(static_cast<long long>(level)) : nlohmann::json(level);
      SCOPED_TRACE(e.Path() + " = " + std::to_string(level));
      ExpectSameEffects(WithEffect(base, e.effect, level),
                        ParseScenario(document, "exp2", path.parent_path()));
    }
  }
}

TEST(SensitivityStudy, AnIllegalLevelIsAnInputErrorBeforeAnythingRuns) {
  StudyOptions options;
  options.scenarios = {{ScenarioPath("exp2"), SectionKind::kPaper}};
  options.controllers = {"pid"};
  options.effects = {{Effect::kDeadbandV, 0.5, 7.0}};
  try {
    RunStudy(options);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deadband_v (high): expected a number in [0, 6] V, got 7"),
              std::string::npos)
        << e.what();
  }
}

TEST(SensitivityRanking, TiesWithinTheToleranceAndReversedPairs) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(ClearlyBetter(1.0, 1.02, 0.0));
  EXPECT_FALSE(ClearlyBetter(1.0, 1.005, 0.0));
  EXPECT_FALSE(ClearlyBetter(0.001, 0.005, kAngleFloorDeg));  // five times, but below a count
  EXPECT_TRUE(ClearlyBetter(0.001, 0.02, kAngleFloorDeg));
  EXPECT_TRUE(ClearlyBetter(5.0, inf, 0.0));
  EXPECT_FALSE(ClearlyBetter(inf, inf, 0.0));
  Ranking base, now;
  base.values = {1.0, 2.0, 3.0};
  now.values = {2.0, 1.0, 3.0};
  const std::vector<Flip> flips = Flips(base, now);
  ASSERT_EQ(flips.size(), 1u);
  EXPECT_EQ(flips[0].better, 1u);
  EXPECT_EQ(flips[0].worse, 0u);
  now.values = {1.0, 1.005, 3.0};  // a tie is not a reversal
  EXPECT_TRUE(Flips(base, now).empty());
}

// ---- The findings, on a study made by hand: one scenario of the paper's kind, pid and abftsmc,
// backlash (which moves things) and latency (which moves nothing).

// Every joint of a run: rmse_10s, and settling time (none: nullopt).
RunScore Run(double rmse_10s, std::optional<double> settling) {
  RunScore run;
  run.ok = true;
  for (JointMetrics& joint : run.joints) {
    joint.tracking.rmse_10s = rmse_10s;
    joint.tracking.settling_time = settling;
  }
  return run;
}

Study HandMadeStudy() {
  Study study;
  study.scenarios = {"exp-a"};
  study.kinds = {SectionKind::kPaper};
  study.controllers = {"pid", "abftsmc"};
  study.effects = {Levels("backlash_deg"), Levels("latency_samples")};
  study.plants = {{}, {0, false, 0.5}, {0, true, 3.0}, {1, false, 1.0}, {1, true, 3.0}};
  // Per plant, pid then abftsmc. With 3 deg of play abftsmc's rmse_10s drops to a quarter and
  // pid no longer settles; everything else is the baseline's.
  study.runs = {Run(1.0, 1.0), Run(2.0, 2.0),   // baseline
                Run(1.0, 1.0), Run(2.0, 2.0),   // backlash 0.5 deg
                Run(1.0, {}),  Run(0.5, 2.0),   // backlash 3 deg
                Run(1.0, 1.0), Run(2.0, 2.0),   // latency 1 sample
                Run(1.0, 1.0), Run(2.0, 2.0)};  // latency 3 samples
  return study;
}

TEST(SensitivityFindings, AreTypedValuesRenderedAsTheSameSentenceInBothReports) {
  const Study study = HandMadeStudy();
  const std::vector<Finding> findings = StudyFindings(study);
  ASSERT_EQ(findings.size(), 4u);  // backlash, latency unmoved, two spreads of the paper suite

  const auto* backlash = std::get_if<EffectFinding>(&findings[0]);
  ASSERT_NE(backlash, nullptr);
  EXPECT_EQ(backlash->effect, 0u);
  ASSERT_TRUE(backlash->move.has_value());
  EXPECT_EQ(backlash->move->plant, study.PlantOf(0, true));
  EXPECT_EQ(backlash->move->controller, 1u);
  EXPECT_EQ(backlash->move->metric, Metric::kRmse10s);
  EXPECT_DOUBLE_EQ(backlash->move->relative, 0.75);
  ASSERT_EQ(backlash->changes.values.size(), 1u);
  EXPECT_EQ(backlash->changes.values[0].controller, 0u);
  EXPECT_EQ(backlash->changes.values[0].metric, Metric::kSettlingTime);
  EXPECT_FALSE(backlash->changes.values[0].gains);
  EXPECT_EQ(backlash->changes.best.size(), 2u);  // both cells at 3 deg: abftsmc, was pid
  EXPECT_EQ(backlash->changes.flips, 2u);
  EXPECT_EQ(backlash->changes.cells, 4u);  // 2 cells x 2 levels
  EXPECT_EQ(FindingText(study, findings[0]),
            "`backlash_deg` at 3 deg lowers abftsmc's rmse_10s on exp-a from 2 deg to 0.5 deg "
            "(mean of the joints, -75 %; on q1 2 deg → 0.5 deg). 1 run changes kind: pid loses "
            "its settling_time on exp-a at 3 deg. The best changes in 2 of 4 scenario-metric "
            "cells (exp-a rmse_10s at 3 deg: abftsmc (baseline pid); exp-a settling_time at 3 "
            "deg: abftsmc (baseline pid)); 2 pairs of controllers reverse order.");

  const auto* unmoved = std::get_if<UnmovedFinding>(&findings[1]);
  ASSERT_NE(unmoved, nullptr);
  EXPECT_EQ(unmoved->effects, std::vector<size_t>{1});
  EXPECT_EQ(FindingText(study, findings[1]),
            "No headline metric of any controller moves by 0.1 % or more with `latency_samples` "
            "(0 samples to 3 samples).");

  const auto* spread = std::get_if<SpreadFinding>(&findings[3]);
  ASSERT_NE(spread, nullptr);
  EXPECT_EQ(spread->metric, Metric::kSettlingTime);
  EXPECT_DOUBLE_EQ(spread->baseline_spread, 2.0);
  EXPECT_EQ(spread->baseline_scenario, std::optional<size_t>(0));
  EXPECT_TRUE(std::isinf(spread->largest_spread));  // pid never settles at 3 deg

  // sensitivity.json's findings are the Markdown's bullets, in order.
  const nlohmann::json json = StudyJson(study);
  const std::string md = StudyMarkdown(study);
  ASSERT_EQ(json["findings"].size(), findings.size());
  size_t at = md.find("## What it says\n\n");
  ASSERT_NE(at, std::string::npos);
  at += std::string("## What it says\n\n").size();
  for (size_t k = 0; k < findings.size(); ++k) {
    const std::string line = "- " + json["findings"][k].get<std::string>() + "\n";
    EXPECT_EQ(md.compare(at, line.size(), line), 0) << line;
    at += line.size();
  }
}

// The baseline is the ideal plant: a real-arm scenario, stripped, scores exactly what a plain
// run of the ideal scenario scores. ABFTSMC: the real-arm scenarios carry re-tuned gains for
// PID and RCSMC (their "controllers" key, which is not a plant effect and is not stripped).
TEST(SensitivityStudy, StrippedRealArmGivesThePlainIdealRun) {
  StudyOptions options;
  options.scenarios = {{ScenarioPath("real-arm/exp1"), SectionKind::kPaper}};
  options.controllers = {"abftsmc"};
  const Study study = RunStudy(options);
  ASSERT_EQ(study.plants.size(), 1u);
  const RunScore& stripped = study.Run(0, 0, 0);
  ASSERT_TRUE(stripped.ok);
  const ExperimentRun plain = RunExperiment(PrepareScenario(ScenarioPath("exp1")), "abftsmc");
  for (int j = 0; j < kJoints; ++j) {
    const JointTrackingMetrics& ideal = plain.metrics[j].tracking;
    const JointTrackingMetrics& got = stripped.joints[j].tracking;
    EXPECT_EQ(got.rmse_10s, ideal.rmse_10s) << "q" << j + 1;
    EXPECT_EQ(got.rmse, ideal.rmse) << "q" << j + 1;
    EXPECT_EQ(got.settling_time, ideal.settling_time) << "q" << j + 1;
    EXPECT_EQ(got.steady_rmse, ideal.steady_rmse) << "q" << j + 1;
    EXPECT_EQ(got.limit_cycle, ideal.limit_cycle) << "q" << j + 1;
  }
  EXPECT_EQ(study.scenarios[0], "real-arm-exp1");
}

// exp2's first step and the first two of the small steps (4 s each, as in the whole scenario:
// the limit cycle is measured over each step's last 2 s), written into `dir`.
StudyOptions SmallStudy(int jobs, const fs::path& dir) {
  StudyOptions options;
  options.scenarios = {{CutScenario("exp2", 5, dir), SectionKind::kPaper},
                       {CutScenario("precision/small-steps", 8, dir), SectionKind::kPrecision}};
  options.controllers = {"pid", "abftsmc"};
  options.effects = {Levels("backlash_deg")};
  options.jobs = jobs;
  return options;
}

TEST(SensitivityStudy, SameResultsOnOneAndOnTwoThreadsAndBacklashMovesTheLimitCycle) {
  const fs::path dir =
      fs::temp_directory_path() / ("eodbench_sensitivity_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Study one = RunStudy(SmallStudy(1, dir));
  const Study two = RunStudy(SmallStudy(2, dir));
  fs::remove_all(dir);
  EXPECT_EQ(one.jobs, 1);
  EXPECT_EQ(two.jobs, 2);
  ASSERT_EQ(one.runs.size(), 3u * 2u * 2u);
  EXPECT_EQ(StudyJson(one).dump(), StudyJson(two).dump());
  EXPECT_EQ(StudyMarkdown(one), StudyMarkdown(two));
  EXPECT_TRUE(one.failures.empty());
  // 3 deg of play makes pid hunt on the small steps: its limit cycle grows beyond the
  // baseline's, and the report says so.
  const size_t precision = 1, pid = 0;
  const double base = Headline(one.Run(0, precision, pid), Metric::kLimitCycle);
  const double play = Headline(one.Run(one.PlantOf(0, true), precision, pid), Metric::kLimitCycle);
  EXPECT_GT(play, 1.5 * base) << "baseline " << base << " deg, with 3 deg of backlash " << play;
  const std::string md = StudyMarkdown(one);
  EXPECT_NE(md.find("## `backlash_deg`"), std::string::npos);
  EXPECT_NE(md.find("## What it says"), std::string::npos);
}

}  // namespace
}  // namespace eodbench
