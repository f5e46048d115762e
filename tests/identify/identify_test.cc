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

TEST(FitBounds, DefaultsAreThePlausibleRanges) {
  const FitBounds b;
  EXPECT_EQ(b.continuous[0].lower, 0.3);
  EXPECT_EQ(b.continuous[0].upper, 0.5);
  EXPECT_EQ(b.continuous[1].lower, 5.0);
  EXPECT_EQ(b.continuous[1].upper, 30.0);
  EXPECT_EQ(b.continuous[2].lower, 0.5);
  EXPECT_EQ(b.continuous[2].upper, 3.0);
  EXPECT_EQ(b.latency, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(b.continuous[4].lower, 1.0);
  EXPECT_EQ(b.continuous[4].upper, 1.4);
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

TEST(ProfileVerdict, ReadsTheShapeOfTheProfile) {
  const Profile valley{"x", {0, 1, 2}, {1.0, 0.1, 1.0}, ""};
  EXPECT_EQ(ProfileVerdict(valley, 1, 0.1), "identified");
  const Profile flat{"x", {0, 1, 2}, {0.11, 0.1, 0.12}, ""};
  EXPECT_EQ(ProfileVerdict(flat, 1, 0.1), "flat");
  const Profile edge{"x", {0, 1, 2}, {0.1, 0.5, 1.0}, ""};
  EXPECT_EQ(ProfileVerdict(edge, 0, 0.1), "at its lower bound");
  const Profile one{"x", {0, 1, 2}, {0.1, 0.1, 1.0}, ""};
  EXPECT_EQ(ProfileVerdict(one, 1, 0.1), "bounded on one side only");
  // With a large J, a rise of 0.3 is jitter, not information.
  const Profile noisy{"x", {0, 1, 2}, {12.3, 12.0, 12.3}, ""};
  EXPECT_EQ(ProfileVerdict(noisy, 1, 12.0), "flat");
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
// fitted from the Latin-hypercube starts. Every
// parameter whose profile is not flat must come back within 15 % of its range of the truth
// (measured: eta 0.405 for 0.42, drag 13.75 for 15, R 1.235 for 1.2, J 3e-5), and at least two
// must have an informative profile, so that the test can fail.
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
  options.jobs = 2;
  const FitResult fit = FitRealArm(exp1, generated.ours, bounds, options);
  std::filesystem::remove_all(dir);
  EXPECT_LT(fit.at_best.objective, 0.02);
  int informative = 0;
  for (int k : {0, 1, 4}) {
    const Profile& p = fit.profiles[k];
    std::string profile;
    for (size_t i = 0; i < p.values.size(); ++i) {
      profile += " " + std::to_string(p.values[i]) + ":" + std::to_string(p.objective[i]);
    }
    SCOPED_TRACE(std::string(EffectInfo(kFitEffects[k]).key) + " (" + p.verdict + "):" + profile);
    if (p.verdict == "flat") continue;  // reported as not identifiable: no claim on the value
    ++informative;
    const double range = bounds.continuous[k].upper - bounds.continuous[k].lower;
    EXPECT_NEAR(fit.best.x[k], truth.x[k], 0.15 * range) << EffectInfo(kFitEffects[k]).key;
  }
  EXPECT_GE(informative, 2) << "J at the fit " << fit.at_best.objective;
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
