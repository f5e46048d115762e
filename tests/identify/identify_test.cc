// The identification's building blocks: bounds, the objective, and recovery of known values
// from synthetic "paper" numbers generated on the simulator.
#include "bench/identify/identify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/identify/prediction.h"
#include "bench/io/files.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/scenario/scenario.h"
#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

std::filesystem::path RealArmExp1() {
  return std::filesystem::path(build_paths::SourceDir()) / "scenarios" / "real-arm" / "exp1.json";
}

// The real-arm exp1 cut to its first 10 s, written into `dir`: the six fitted numbers only look
// at those (the paper's RMSE window is the first 10 s, and the joints settle within about 1 s),
// for a third of the simulation. ObjectiveIsZeroAtTheGeneratingPoint checks that the cut gives
// the whole run's six numbers.
std::filesystem::path RealArmExp1FirstTenSeconds(const std::filesystem::path& dir) {
  nlohmann::json exp1 = ReadJsonFile(RealArmExp1());
  exp1["duration"] = 10;
  exp1["model"] =
      (std::filesystem::path(build_paths::SourceDir()) / "models" / "eod3.xml").string();
  std::ofstream(dir / "exp1.json") << exp1.dump(2);
  return dir / "exp1.json";
}

// The search bounds are what physics allows (the effect table's physical ranges), not the
// prior ranges of the docs.
TEST(FitBounds, DefaultsAreThePhysicalRanges) {
  const FitBounds b;
  EXPECT_EQ(b.continuous[0].lower, 0.25);
  EXPECT_EQ(b.continuous[0].upper, 0.6);
  EXPECT_EQ(b.continuous[1].lower, 0.0);
  EXPECT_EQ(b.continuous[1].upper, 30.0);
  EXPECT_EQ(b.continuous[2].lower, 0.0);
  EXPECT_EQ(b.continuous[2].upper, 3.0);
  EXPECT_EQ(b.continuous[3].lower, 0.0);
  EXPECT_EQ(b.continuous[3].upper, 2.0);
  EXPECT_EQ(b.continuous[4].lower, 0.8);
  EXPECT_EQ(b.continuous[4].upper, 1.5);
  EXPECT_EQ(b.latency, (std::vector<int>{0, 1, 2, 3}));
  for (int k = 0; k < kFitDimensions; ++k) {
    const EffectEntry& e = EffectInfo(kFitEffects[k]);
    EXPECT_EQ(b.continuous[k].lower, e.physical.min) << e.key;
    EXPECT_EQ(b.continuous[k].upper, e.physical.max) << e.key;
  }
}

// What an evaluation runs on (SetPoint on the typed scenario) is what the scenario file with the
// point written in (WithPoint, as --write-scenarios writes it) reads as.
TEST(FitPoint, TypedPointEqualsThePointWrittenIntoTheFile) {
  const FitPoint point{{0.333, 12.5, 0.75, 1.25, 1.111}, 3};
  Scenario typed = ReadScenario(RealArmExp1());
  SetPoint(point, typed.plant, typed.sensors);
  const Scenario parsed = ParseScenario(WithPoint(ReadJsonFile(RealArmExp1()), point), "exp1.json",
                                        RealArmExp1().parent_path());
  for (const EffectEntry& e : Effects()) {
    EXPECT_EQ(EffectValue(e.effect, typed.plant, typed.sensors),
              EffectValue(e.effect, parsed.plant, parsed.sensors))
        << e.key;
  }
  EXPECT_EQ(typed.plant.backlash_deg, Vec3::Constant(0.75));
  EXPECT_EQ(typed.sensors.latency_samples, 3);
}

TEST(FitBounds, RefusesABoundOutsideTheLegalRangeNamingFileKeyAndRange) {
  try {
    ParseFitBounds(nlohmann::json::parse(R"({"worm_efficiency": [0.1, 0.5]})"), "b.json");
    FAIL() << "accepted an efficiency below the legal 0.2";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("b.json"), std::string::npos) << m;
    EXPECT_NE(m.find("worm_efficiency"), std::string::npos) << m;
    EXPECT_NE(m.find("[0.2, 1]"), std::string::npos) << m;
  }
  EXPECT_THROW(ParseFitBounds(nlohmann::json::parse(R"({"drag_nm": [20, 10]})"), "b.json"),
               InputError);
  EXPECT_THROW(ParseFitBounds(nlohmann::json::parse(R"({"latency_samples": [1.5]})"), "b.json"),
               InputError);
  EXPECT_THROW(ParseFitBounds(nlohmann::json::parse(R"({"latency_samples": []})"), "b.json"),
               InputError);
  EXPECT_THROW(ParseFitBounds(nlohmann::json::parse(R"({"mass": [1, 1]})"), "b.json"), InputError);
  const FitBounds ok = ParseFitBounds(
      nlohmann::json::parse(R"({"drag_nm": [10, 10], "latency_samples": [3, 1, 3]})"), "b.json");
  EXPECT_EQ(ok.continuous[1].lower, 10.0);
  EXPECT_EQ(ok.latency, (std::vector<int>{1, 3}));
}

TEST(RangeVerdict, ReadsTheIdentifiedRangeAgainstTheSearchedAndPriorRanges) {
  const FitBound searched{0.0, 3.0};
  const EffectRange prior{0.5, 2.0};
  EXPECT_EQ(RangeVerdict(1.0, 1.5, searched, prior, false), "identified");
  EXPECT_EQ(RangeVerdict(0.0, 0.25, searched, prior, false), "bounded above only");
  EXPECT_EQ(RangeVerdict(2.5, 3.0, searched, prior, false), "bounded below only");
  EXPECT_EQ(RangeVerdict(0.4, 2.1, searched, prior, false), "not identified");
  EXPECT_EQ(RangeVerdict(0.0, 3.0, searched, prior, true), "flat: not identified");
  EXPECT_EQ(RangeVerdict(1.0, 1.0, FitBound{1.0, 1.0}, prior, false), "held fixed");
}

// A synthetic objective: the six log-ratios as functions of the point, so that the method's
// behaviour is checked where the answer is known (and cheaply: no simulation).
using Residuals = std::function<std::array<double, 6>(const FitPoint&)>;
PointObjective Synthetic(Residuals residuals) {
  return [residuals](const FitPoint& p) {
    FitEvaluation e;
    e.ok = true;
    e.log_ratio = residuals(p);
    e.objective = 0.0;
    for (double r : e.log_ratio) e.objective += r * r;
    e.ours.fill(1.0);
    e.settled.fill(true);
    return e;
  };
}
double UnitOf(const FitPoint& p, int k) {
  const EffectRange& r = EffectInfo(kFitEffects[k]).physical;
  return (p.x[k] - r.min) / (r.max - r.min);
}

// A known arm on a curved ridge: η and R trade off along a valley R = 1.4 - 2 (t - 0.5)^2
// (t: η in its searched range, from 0 to 1), with two minima along it (t = 0.25 and 0.75, J 0)
// and a saddle between (J 0.0225). The straight path between the minima leaves the valley (J
// 0.27 halfway), so they are two basins; but the ridge stays within Δ, so neither η nor R is
// identified. Drag and backlash have a clear minimum, deadband does nothing, and latency adds
// at most 0.04.
std::array<double, 6> Ridge(const FitPoint& p) {
  const double t = UnitOf(p, 0);
  const double valley = 1.4 - 2.0 * (t - 0.5) * (t - 0.5);
  return {4.0 * (p.x[4] - valley), 0.15 * std::sin(2.0 * M_PI * (t - 0.25)),
          5.0 * (p.x[2] - 0.2),    2.0 * (p.x[1] / 30.0 - 0.5),
          0.1 * (p.latency - 1),   0.0};
}

FitOptions SyntheticOptions(int jobs) {
  FitOptions o;
  o.starts = 8;
  o.budget = 150;
  o.profile_points = 9;
  o.profile_budget = 80;
  o.refine = 4;
  o.jobs = jobs;
  return o;
}

TEST(Identification, FindsBothBasinsOfARidgeAndMarksTheRidgeNotIdentified) {
  const FitResult fit = FitObjective(Synthetic(Ridge), FitNumbers{1, 1, 1, 1, 1, 1}, FitBounds{},
                                     SyntheticOptions(2));
  EXPECT_LE(fit.at_best.objective, kEvidenceDelta);
  // A basin near each minimum: t = 0.25 (η 0.3375) and t = 0.75 (η 0.5125).
  bool low = false;
  bool high = false;
  for (const Basin& b : fit.basins) {
    low = low || std::abs(UnitOf(b.point, 0) - 0.25) < 0.1;
    high = high || std::abs(UnitOf(b.point, 0) - 0.75) < 0.1;
  }
  EXPECT_TRUE(low && high) << fit.basins.size() << " basins";
  EXPECT_GE(fit.basins.size(), 2u);
  EXPECT_EQ(fit.profiles[0].verdict, "flat: not identified");  // η along the whole ridge
  EXPECT_EQ(fit.profiles[4].verdict, "not identified");        // R: 0.9-1.4 holds the prior
  EXPECT_NEAR(fit.profiles[4].identified_min, 0.9 - std::sqrt(kEvidenceDelta) / 4.0, 0.03);
  EXPECT_NEAR(fit.profiles[4].identified_max, 1.4 + std::sqrt(kEvidenceDelta) / 4.0, 0.03);
  EXPECT_EQ(fit.profiles[1].verdict, "identified");  // drag: 15 ± 3.35 N m
  EXPECT_NEAR(fit.profiles[1].identified_min, 15.0 - 15.0 * std::sqrt(kEvidenceDelta), 0.5);
  EXPECT_NEAR(fit.profiles[1].identified_max, 15.0 + 15.0 * std::sqrt(kEvidenceDelta), 0.5);
  EXPECT_EQ(fit.profiles[2].verdict, "identified");  // backlash: 0.2 ± 0.045°
  EXPECT_NEAR(fit.profiles[2].identified_min, 0.2 - std::sqrt(kEvidenceDelta) / 5.0, 0.03);
  EXPECT_NEAR(fit.profiles[2].identified_max, 0.2 + std::sqrt(kEvidenceDelta) / 5.0, 0.03);
  EXPECT_EQ(fit.profiles[3].verdict, "flat: not identified");  // deadband
  EXPECT_EQ(fit.profiles[5].verdict, "flat: not identified");  // latency: J 0.01, 0, 0.01, 0.04
  // The evidence set: every arm within Δ, the fit first.
  ASSERT_FALSE(fit.evidence.empty());
  EXPECT_EQ(fit.evidence[0].label, "fit");
  for (const EvidenceArm& a : fit.evidence) {
    EXPECT_LE(a.objective, fit.at_best.objective + kEvidenceDelta) << a.label;
  }
  EXPECT_GE(fit.evidence.size(), 4u);
}

// A slice is not a profile: here η and R only matter through their difference, with a slight
// pull of η towards its lower bound. The fit sits there; a slice through η (R frozen) rises
// steeply away from it and would read "at its lower bound", but with R re-optimised the profile
// stays within Δ everywhere: η is not identified.
std::array<double, 6> Tradeoff(const FitPoint& p) {
  const double te = UnitOf(p, 0);
  const double tr = UnitOf(p, 4);
  return {5.0 * (te - tr),
          0.1 * std::sqrt(te),
          3.0 * (p.x[2] - 1.0),
          2.0 * (p.x[1] / 30.0 - 0.5),
          0.0,
          0.0};
}

TEST(Identification, AProfileReOptimisesTheOthersWhereASliceWouldNot) {
  const FitResult fit = FitObjective(Synthetic(Tradeoff), FitNumbers{1, 1, 1, 1, 1, 1}, FitBounds{},
                                     SyntheticOptions(2));
  EXPECT_LT(UnitOf(fit.best, 0), 0.05);
  EXPECT_EQ(fit.profiles[0].slice_verdict, "bounded above only") << "a slice: at its lower bound";
  EXPECT_EQ(fit.profiles[0].verdict, "flat: not identified");
  EXPECT_EQ(fit.profiles[4].verdict, "flat: not identified");
  EXPECT_EQ(fit.profiles[2].verdict, "identified");
}

// The same outcome, bit for bit, on one thread and on two.
TEST(Identification, SameResultForOneOrTwoJobs) {
  const FitResult one = FitObjective(Synthetic(Ridge), FitNumbers{1, 1, 1, 1, 1, 1}, FitBounds{},
                                     SyntheticOptions(1));
  const FitResult two = FitObjective(Synthetic(Ridge), FitNumbers{1, 1, 1, 1, 1, 1}, FitBounds{},
                                     SyntheticOptions(2));
  EXPECT_EQ(one.best.x, two.best.x);
  EXPECT_EQ(one.evaluations, two.evaluations);
  ASSERT_EQ(one.basins.size(), two.basins.size());
  for (size_t k = 0; k < one.profiles.size(); ++k) {
    EXPECT_EQ(one.profiles[k].objective, two.profiles[k].objective);
    EXPECT_EQ(one.profiles[k].identified_min, two.profiles[k].identified_min);
    EXPECT_EQ(one.profiles[k].identified_max, two.profiles[k].identified_max);
  }
  ASSERT_EQ(one.evidence.size(), two.evidence.size());
}

// The objective at the point that generated the target is exactly zero: the same simulation
// gives the same numbers.
TEST(Identification, ObjectiveIsZeroAtTheGeneratingPoint) {
  const FitPoint truth{{0.42, 15.0, 0.0, 1.0, 1.2}, 2};
  const FitEvaluation generated = EvaluatePoint(RealArmExp1(), FitNumbers{1, 1, 1, 1, 1, 1}, truth);
  ASSERT_TRUE(generated.ok);
  const FitEvaluation again = EvaluatePoint(RealArmExp1(), generated.ours, truth);
  EXPECT_EQ(again.objective, 0.0);
  const FitEvaluation elsewhere =
      EvaluatePoint(RealArmExp1(), generated.ours, FitPoint{{0.32, 28.0, 0.0, 1.0, 1.2}, 2});
  EXPECT_GT(elsewhere.objective, 0.01);
  // The first 10 s alone give the same six numbers, bit for bit.
  const std::filesystem::path dir = testing::ScratchFolder("identify_cut");
  EXPECT_EQ(EvaluatePoint(RealArmExp1FirstTenSeconds(dir), generated.ours, truth).objective, 0.0);
  std::filesystem::remove_all(dir);
}

// Synthetic recovery: "paper" numbers generated at known values (latency, backlash and deadband
// held at the truth, and exp1 cut to the 10 s its six numbers look at, to keep it cheap),
// fitted from the Latin-hypercube starts. The fit must explain the numbers (J < 0.02) and
// every identified range must hold the truth.
TEST(Identification, RecoversKnownValuesFromSyntheticNumbers) {
  const std::filesystem::path dir = testing::ScratchFolder("identify_recovery");
  const std::filesystem::path exp1 = RealArmExp1FirstTenSeconds(dir);
  const FitPoint truth{{0.42, 15.0, 0.0, 1.0, 1.2}, 2};
  const FitEvaluation generated = EvaluatePoint(exp1, FitNumbers{1, 1, 1, 1, 1, 1}, truth);
  ASSERT_TRUE(generated.ok);
  for (bool s : generated.settled) ASSERT_TRUE(s) << "the synthetic target must settle";
  FitBounds bounds;
  bounds.continuous[2] = {0.0, 0.0};
  bounds.continuous[3] = {1.0, 1.0};
  bounds.latency = {2};
  FitOptions options;
  options.starts = 6;
  options.budget = 30;
  options.profile_points = 5;
  options.profile_budget = 8;
  options.refine = 1;
  options.jobs = 2;
  const FitResult fit = FitRealArm(exp1, generated.ours, bounds, options);
  std::filesystem::remove_all(dir);
  EXPECT_LT(fit.at_best.objective, 0.02);
  // The truth explains the numbers exactly, so it lies inside every identified range, whatever
  // the verdict (on this cut run η, drag and R trade off: none need be identified).
  for (int k : {0, 1, 4}) {
    const Profile& p = fit.profiles[k];
    std::string profile;
    for (size_t i = 0; i < p.values.size(); ++i) {
      profile += " " + std::to_string(p.values[i]) + ":" + std::to_string(p.objective[i]);
    }
    SCOPED_TRACE(std::string(EffectInfo(kFitEffects[k]).key) + " (" + p.verdict + "):" + profile);
    EXPECT_LE(p.identified_min, truth.x[k]);
    EXPECT_GE(p.identified_max, truth.x[k]);
    // And the profile is low near the truth: the value nearest to it is within Δ.
    size_t nearest = 0;
    for (size_t i = 1; i < p.values.size(); ++i) {
      if (std::abs(p.values[i] - truth.x[k]) < std::abs(p.values[nearest] - truth.x[k]))
        nearest = i;
    }
    EXPECT_LE(p.objective[nearest], fit.at_best.objective + kEvidenceDelta);
  }
  EXPECT_EQ(fit.profiles[2].verdict, "held fixed");
  EXPECT_EQ(fit.best.latency, 2);
}

}  // namespace
}  // namespace eodbench

namespace eodbench {
namespace {

std::filesystem::path RealArm(const char* name) {
  return std::filesystem::path(build_paths::SourceDir()) / "scenarios" / "real-arm" / name;
}

// exp2 starts at (90, 120, 90) and steps to (100, 130, 100), then (120, 145, 80): the first two
// steps become 14, 10, 10 degrees in the same directions; the later steps stay.
TEST(PaperSizeSteps, ResizeTheFirstTwoStepsInOurDirections) {
  const nlohmann::json exp2 = ReadJsonFile(RealArm("exp2.json"));
  const nlohmann::json resized = WithPaperSizeSteps(exp2);
  EXPECT_EQ(resized["reference"]["table"][0]["q"], nlohmann::json({104.0, 130.0, 100.0}));
  EXPECT_EQ(resized["reference"]["table"][1]["q"], nlohmann::json({118.0, 140.0, 90.0}));
  EXPECT_EQ(resized["reference"]["table"][2], exp2["reference"]["table"][2]);
  EXPECT_EQ(resized["reference"]["table"][3], exp2["reference"]["table"][3]);
}

TEST(FittedScenario, WritesTheFitAndTheGainsKeepingTheFilesOrder) {
  const std::string text = ReadTextFile(RealArm("exp3.json"));
  const FitPoint fit{{0.333, 12.5, 0.75, 1.25, 1.111}, 3};
  const std::map<std::string, nlohmann::json> tuned = {{"pid", {{"kp", 1.5}}}};
  const std::string out = FittedScenarioText(text, "exp3.json", fit, tuned);
  const nlohmann::json d = nlohmann::json::parse(out);
  EXPECT_EQ(d["plant"]["worm_efficiency"], 0.333);
  EXPECT_EQ(d["plant"]["drag_nm"], 12.5);
  EXPECT_EQ(d["plant"]["resistance_scale"], 1.111);
  EXPECT_EQ(d["sensors"]["latency_samples"], 3);
  EXPECT_EQ(d["controllers"], nlohmann::json({{"pid", {{"kp", 1.5}}}}));
  EXPECT_EQ(d["payload_mass"], 10);  // untouched
  // The file's own key order: "$schema" first, "controllers" last.
  EXPECT_EQ(out.find("\"$schema\""), 4u);
  EXPECT_GT(out.find("\"controllers\""), out.find("\"reference\""));
  // And it is still a valid scenario.
  EXPECT_NO_THROW(ParseScenario(d, "exp3.json", RealArm("exp3.json").parent_path()));
}

}  // namespace
}  // namespace eodbench
