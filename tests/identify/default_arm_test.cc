// The default real arm, everywhere it is used: the precision suite runs on it, the evidence
// campaign draws the identified ranges of reports/identification.json, and what
// `identify --write-scenarios` writes for both.
#include "bench/identify/default_arm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "bench/io/json_reader.h"
#include "bench/report/tables.h"
#include "tests/build_paths.h"

namespace eodbench {
namespace {

std::filesystem::path Source(const std::string& relative) {
  return std::filesystem::path(build_paths::SourceDir()) / relative;
}

// The precision suite's scenarios hold the default arm's values: plant, sensing chain and the
// gains tuned on it, exactly those of the fitted real-arm exp1. A test, not a convention.
TEST(DefaultArm, ThePrecisionSuiteRunsOnTheDefaultRealArm) {
  const nlohmann::json arm = ReadJsonFile(Source("scenarios/real-arm/exp1.json"));
  int checked = 0;
  for (const TablesSection& section : DefaultSections(Source("scenarios"))) {
    if (section.kind != SectionKind::kPrecision) continue;
    for (const std::filesystem::path& file : section.scenarios) {
      SCOPED_TRACE(file.string());
      const nlohmann::json d = ReadJsonFile(file);
      EXPECT_EQ(d["plant"], arm["plant"]);
      EXPECT_EQ(d["sensors"], arm["sensors"]);
      EXPECT_EQ(d["controllers"], arm["controllers"]);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
}

// The three real-arm experiments are one arm.
TEST(DefaultArm, TheRealArmExperimentsShareOneArm) {
  const nlohmann::json exp1 = ReadJsonFile(Source("scenarios/real-arm/exp1.json"));
  for (const char* e : {"exp2", "exp3"}) {
    const nlohmann::json d = ReadJsonFile(Source(std::string("scenarios/real-arm/") + e + ".json"));
    EXPECT_EQ(d["plant"], exp1["plant"]) << e;
    EXPECT_EQ(d["sensors"], exp1["sensors"]) << e;
    EXPECT_EQ(d["controllers"], exp1["controllers"]) << e;
  }
}

// campaigns/real-arm.json draws each fitted effect over the identified range that the committed
// identification reports (outwards to the scenario files' decimals), and the latency over the
// grid latencies within Δ of the fit; campaigns/real-arm-prior.json keeps the prior ranges
// (tests/bench/effect_table_test.cc).
TEST(DefaultArm, TheEvidenceCampaignDrawsTheIdentifiedRanges) {
  const nlohmann::json id = ReadJsonFile(Source("reports/identification.json"));
  const nlohmann::json campaign = ReadJsonFile(Source("campaigns/real-arm.json"));
  const double threshold = id["threshold"].get<double>();
  int drawn = 0;
  for (const nlohmann::json& p : id["profiles"]) {
    const std::string key = p["key"].get<std::string>();
    SCOPED_TRACE(key);
    const auto k = std::find_if(kFitEffects.begin(), kFitEffects.end(),
                                [&](Effect e) { return EffectInfo(e).key == key; });
    const bool latency = k == kFitEffects.end();
    const EffectEntry& e = EffectInfo(latency ? kFitLatency : *k);
    for (const auto& item : campaign["vary"].items()) {
      const std::string pointer = item.key();
      if (pointer != e.Pointer() && pointer.rfind(e.Pointer() + "/", 0) != 0) continue;
      ++drawn;
      if (latency) {
        nlohmann::json within = nlohmann::json::array();
        for (size_t g = 0; g < p["values"].size(); ++g) {
          if (p["objective"][g].get<double>() <= threshold)
            within.push_back(p["values"][g].get<int>());
        }
        EXPECT_EQ(item.value()["choice"], within) << pointer;
      } else {
        const int decimals = kFitDecimals[k - kFitEffects.begin()];
        const double scale = std::pow(10.0, decimals);
        const double lo = p["identified"][0].get<double>();
        const double hi = p["identified"][1].get<double>();
        const double a = item.value()["uniform"][0].get<double>();
        const double b = item.value()["uniform"][1].get<double>();
        EXPECT_LE(a, lo + 1e-9) << pointer;
        EXPECT_GT(a, lo - 1.0 / scale - 1e-9) << pointer;
        EXPECT_GE(b, hi - 1e-9) << pointer;
        EXPECT_LT(b, hi + 1.0 / scale + 1e-9) << pointer;
      }
    }
  }
  // η, drag and backlash per motor, deadband and R for the arm, the latency.
  EXPECT_EQ(drawn, 3 + 3 + 3 + 1 + 1 + 1);
}

// What --write-scenarios writes: a precision scenario takes the arm's plant, sensors and
// controllers and keeps everything else in its own order; the evidence campaign's fitted
// draws become the ranges, the others stay.
TEST(DefaultArm, WritesTheArmAndTheRangesKeepingEverythingElse) {
  const nlohmann::json arm = {{"plant", {{"worm_efficiency", 0.45}}},
                              {"sensors", {{"latency_samples", 1}}},
                              {"controllers", {{"pid", {{"kp", 100}}}}}};
  const std::string scenario =
      R"({"name": "x", "plant": {"worm_efficiency": 0.4}, "duration": 5, "sensors": {}})";
  const nlohmann::ordered_json out =
      nlohmann::ordered_json::parse(DefaultArmScenarioText(scenario, "x.json", arm));
  EXPECT_EQ(out["plant"]["worm_efficiency"], 0.45);
  EXPECT_EQ(out["sensors"]["latency_samples"], 1);
  EXPECT_EQ(out["controllers"]["pid"]["kp"], 100);
  EXPECT_EQ(out.begin().key(), "name");
  EXPECT_EQ(out["duration"], 5);

  FitResult fit;
  fit.at_best.objective = 0.2;
  fit.threshold = 0.25;
  for (int k = 0; k <= kFitDimensions; ++k) {
    Profile p;
    p.identified_min = 0.1234;
    p.identified_max = 0.5678;
    if (k == kFitDimensions) {
      p.values = {0, 1, 2, 3};
      p.objective = {0.21, 0.2, 0.3, 0.24};
    }
    fit.profiles.push_back(p);
  }
  const std::string campaign =
      R"({"vary": {"/plant/backlash_deg/1": {"uniform": [0.5, 3]},
                   "/plant/supply_v": {"uniform": [10.5, 12.6]},
                   "/sensors/latency_samples": {"choice": [1, 2, 3]}}})";
  const nlohmann::json c = nlohmann::json::parse(EvidenceCampaignText(campaign, "c.json", fit));
  EXPECT_EQ(c["vary"]["/plant/backlash_deg/1"]["uniform"], nlohmann::json({0.123, 0.568}));
  EXPECT_EQ(c["vary"]["/plant/supply_v"]["uniform"], nlohmann::json({10.5, 12.6}));
  EXPECT_EQ(c["vary"]["/sensors/latency_samples"]["choice"], nlohmann::json({0, 1, 3}));
  EXPECT_THROW(EvidenceCampaignText(R"({"vary": {"/plant/supply_v": {"uniform": [11, 12]}}})",
                                    "c.json", fit),
               std::invalid_argument);
}

}  // namespace
}  // namespace eodbench
