// scenarios/scenario.schema.json (for editors) agrees with the scenarios and with the reader.
#include <gtest/gtest.h>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/plant/effect_table.h"
#include "bench/scenario/scenario.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

class ScenarioSchema : public ::testing::Test {
 protected:
  void SetUp() override {
    document_ = ReadJsonFile(testing::SourceDir() / "scenarios/scenario.schema.json");
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter adapter(document_);
    parser.populateSchema(adapter, schema_);
  }
  bool Valid(const nlohmann::json& scenario) {
    valijson::Validator validator;
    valijson::adapters::NlohmannJsonAdapter target(scenario);
    return validator.validate(schema_, target, nullptr);
  }
  nlohmann::json document_;
  valijson::Schema schema_;
};

TEST_F(ScenarioSchema, ThePaperScenariosValidate) {
  for (const char* name :
       {"exp1", "exp2", "exp3", "real-arm/exp1", "real-arm/exp2", "real-arm/exp3"}) {
    const nlohmann::json s = ReadJsonFile(testing::ScenarioPath(name));
    EXPECT_TRUE(Valid(s)) << name;
    EXPECT_NO_THROW(ReadScenario(testing::ScenarioPath(name))) << name;
  }
}

TEST_F(ScenarioSchema, TheRealArmScenariosSetEveryEffect) {
  for (const char* name : {"real-arm/exp1", "real-arm/exp2", "real-arm/exp3"}) {
    const Scenario s = ReadScenario(testing::ScenarioPath(name));
    EXPECT_TRUE(s.plant.HasWormGear() && s.plant.HasBacklash()) << name;
    EXPECT_TRUE(s.plant.drag_nm && s.plant.supply_v) << name;
    EXPECT_GT(s.plant.deadband_v.minCoeff(), 0.0) << name;
    // The latency is set explicitly (the fit may put it at 0 samples, as it does today).
    EXPECT_TRUE(ReadJsonFile(testing::ScenarioPath(name))["sensors"].contains("latency_samples"))
        << name;
    EXPECT_NE(s.plant.resistance_scale, Vec3::Ones()) << name;
  }
}

// The schema's copy of the effect table (bench/plant/effect_table.h): the same plant keys, and
// every effect's legal range, for one number and for each of [q1, q2, q3].
TEST_F(ScenarioSchema, GivesTheEffectTablesKeysAndLegalRanges) {
  const nlohmann::json& plant = document_["properties"]["plant"]["properties"];
  const nlohmann::json& sensors = document_["properties"]["sensors"]["oneOf"][1]["properties"];
  size_t plant_keys = 0;
  for (const EffectEntry& e : Effects()) {
    const std::string key(e.key);
    SCOPED_TRACE(e.Path());
    const nlohmann::json range = {e.legal.min, e.legal.max};
    if (e.section == EffectSection::kPlant) {
      ++plant_keys;
      ASSERT_TRUE(plant.contains(key));
      const nlohmann::json& number = plant[key]["oneOf"][0];
      const nlohmann::json& items = plant[key]["oneOf"][1]["items"];
      EXPECT_EQ(nlohmann::json({number["minimum"], number["maximum"]}), range);
      EXPECT_EQ(nlohmann::json({items["minimum"], items["maximum"]}), range);
    } else {
      ASSERT_TRUE(sensors.contains(key));
      EXPECT_EQ(sensors[key]["type"], e.whole() ? "integer" : "number");
      EXPECT_EQ(nlohmann::json({sensors[key]["minimum"], sensors[key]["maximum"]}), range);
    }
  }
  EXPECT_EQ(plant.size(), plant_keys);
}

TEST_F(ScenarioSchema, SchemaAndReaderBothRejectTheSameMistakes) {
  const nlohmann::json good = ReadJsonFile(testing::ScenarioPath("exp2"));
  const std::vector<std::pair<std::string, nlohmann::json>> mistakes = {
      {"/duration", -1},
      {"/duration", nullptr},
      {"/duration", "20"},
      {"/payload_mass", -0.5},
      {"/initial_pose", nlohmann::json::array({1, 2})},
      {"/durtion", 3},
      {"/sensors/mode", "perfect"},
      {"/reference/type", "spline"},
      {"/timestep", 1e300},
      {"/plant", 3},
      {"/plant/worm_efficiency", 0.1},
      {"/plant/worm_efficiency", 1.5},
      {"/plant/drag_nm", -1},
      {"/plant/backlash_deg", nlohmann::json::array({1, 11, 1})},
      {"/plant/deadband_v", "1"},
      {"/plant/supply_v", 3},
      {"/plant/mass_scale", 0},
      {"/plant/kt_scale", nlohmann::json::array({1, 1})},
      {"/plant/resistance_scale", 3},
      {"/plant/rotor_inertia_scale", nullptr},
      {"/plant/damping_scale", -1},
      {"/plant/efficiency", 0.4},
      {"/sensors/latency_samples", 1.5},
      {"/sensors/latency_samples", 21},
      {"/disturbances", nlohmann::json::object()},
      {"/disturbances",
       nlohmann::json::array({{{"joint", 4}, {"t", 1}, {"duration", 1}, {"torque_nm", 5}}})},
      {"/disturbances",
       nlohmann::json::array({{{"joint", 1}, {"t", 1}, {"duration", 0}, {"torque_nm", 5}}})},
      {"/disturbances", nlohmann::json::array({{{"joint", 1}, {"t", 1}, {"torque_nm", 5}}})},
      {"/payload_attach_at", -1}};
  for (const auto& [pointer, value] : mistakes) {
    nlohmann::json bad = good;
    bad[nlohmann::json::json_pointer(pointer)] = value;
    EXPECT_FALSE(Valid(bad)) << pointer << " = " << value;
    EXPECT_THROW(ParseScenario(bad, "bad.json", testing::SourceDir() / "scenarios"), InputError)
        << pointer << " = " << value;
  }
}

// campaigns/campaign.schema.json agrees with the shipped campaigns and with the reader.
class CampaignSchema : public ::testing::Test {
 protected:
  void SetUp() override {
    document_ = ReadJsonFile(testing::SourceDir() / "campaigns/campaign.schema.json");
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter adapter(document_);
    parser.populateSchema(adapter, schema_);
  }
  bool Valid(const nlohmann::json& campaign) {
    valijson::Validator validator;
    valijson::adapters::NlohmannJsonAdapter target(campaign);
    return validator.validate(schema_, target, nullptr);
  }
  nlohmann::json document_;
  valijson::Schema schema_;
};

TEST_F(CampaignSchema, TheShippedCampaignsValidate) {
  for (const auto& entry :
       std::filesystem::directory_iterator(testing::SourceDir() / "campaigns")) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "campaign.schema.json")
      continue;
    EXPECT_TRUE(Valid(ReadJsonFile(entry.path()))) << entry.path();
  }
  EXPECT_TRUE(Valid(ReadJsonFile(testing::SourceDir() / "tests/bench/data/small_campaign.json")));
  // The criterion's three accepted forms.
  nlohmann::json with = ReadJsonFile(testing::SourceDir() / "tests/bench/data/small_campaign.json");
  for (const nlohmann::json& criterion : {nlohmann::json("tool"), nlohmann::json("joint"),
                                          nlohmann::json{{"tool_limit_cycle_mm", 3}}}) {
    with["criterion"] = criterion;
    EXPECT_TRUE(Valid(with)) << criterion;
  }
  // A controller's parameters from a file.
  with["controllers"][1] = {{"name", "rcsmc"}, {"label", "rcsmc-file"}, {"params_file", "r.json"}};
  EXPECT_TRUE(Valid(with));
}

TEST_F(CampaignSchema, RejectsTheMistakesTheReaderRejects) {
  const nlohmann::json good =
      ReadJsonFile(testing::SourceDir() / "tests/bench/data/small_campaign.json");
  const std::vector<std::pair<std::string, nlohmann::json>> mistakes = {
      {"/samples", 0},
      {"/samples", "5"},
      {"/seed", -1},
      {"/seeds", 3},
      {"/scenarios", nlohmann::json::array()},
      {"/vary/~1payload_mass", {{"gaussian", {0, 1}}}},
      {"/score", "speed"},
      {"/criterion", "elbow"},
      {"/criterion", 2.2},
      {"/criterion", {{"tool_limit_cycle_mm", 0}}},
      {"/criterion", {{"limit_cycle_mm", 2}}},
      {"/vary/~1payload_mass", {{"uniform", {0}}}},
      {"/controllers/1/params_file", "r.json"},  // beside its "params": one or the other
      {"/controllers/0", {{"name", "pid"}, {"params_file", 3}}}};
  for (const auto& [pointer, value] : mistakes) {
    nlohmann::json bad = good;
    bad[nlohmann::json::json_pointer(pointer)] = value;
    EXPECT_FALSE(Valid(bad)) << pointer << " = " << value;
  }
}

}  // namespace
}  // namespace eodbench
