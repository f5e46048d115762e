// The effect table (bench/plant/effect_table.h): one entry per effect, each key finds its entry,
// each entry writes the member it names, the ranges nest, "off" is the ideal arm; and the
// scenario reader, the shipped real-arm campaign and the docs agree with it.
#include "bench/plant/effect_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/plant/mujoco_model.h"
#include "bench/scenario/scenario.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

// Every member of the two structs (the pulses by their number), to compare bit for bit.
auto Members(const PlantEffects& p, const SensorConfig& s) {
  return std::make_tuple(p.worm_efficiency, p.drag_nm, p.backlash_deg, p.deadband_v, p.supply_v,
                         p.mass_scale, p.kt_scale, p.resistance_scale, p.rotor_inertia_scale,
                         p.damping_scale, p.disturbances.size(), p.payload_attach_at,
                         s.latency_samples, s.encoder_bits, s.noise_std_deg);
}

// Each key and the member it must write, by hand.
struct ByHand {
  const char* key;
  std::function<void(PlantEffects&, SensorConfig&, double)> write;
};
const std::vector<ByHand>& Expected() {
  static const std::vector<ByHand> expected = {
      {"worm_efficiency",
       [](PlantEffects& p, SensorConfig&, double v) { p.worm_efficiency = Vec3::Constant(v); }},
      {"drag_nm", [](PlantEffects& p, SensorConfig&, double v) { p.drag_nm = Vec3::Constant(v); }},
      {"backlash_deg",
       [](PlantEffects& p, SensorConfig&, double v) { p.backlash_deg = Vec3::Constant(v); }},
      {"deadband_v",
       [](PlantEffects& p, SensorConfig&, double v) { p.deadband_v = Vec3::Constant(v); }},
      {"supply_v",
       [](PlantEffects& p, SensorConfig&, double v) { p.supply_v = Vec3::Constant(v); }},
      {"mass_scale",
       [](PlantEffects& p, SensorConfig&, double v) { p.mass_scale = Vec3::Constant(v); }},
      {"kt_scale",
       [](PlantEffects& p, SensorConfig&, double v) { p.kt_scale = Vec3::Constant(v); }},
      {"resistance_scale",
       [](PlantEffects& p, SensorConfig&, double v) { p.resistance_scale = Vec3::Constant(v); }},
      {"rotor_inertia_scale",
       [](PlantEffects& p, SensorConfig&, double v) { p.rotor_inertia_scale = Vec3::Constant(v); }},
      {"damping_scale",
       [](PlantEffects& p, SensorConfig&, double v) { p.damping_scale = Vec3::Constant(v); }},
      {"latency_samples",
       [](PlantEffects&, SensorConfig& s, double v) { s.latency_samples = static_cast<int>(v); }},
  };
  return expected;
}

TEST(EffectTable, OneEntryPerEffectInEnumOrderWithUniqueKeys) {
  ASSERT_EQ(Effects().size(), static_cast<size_t>(kEffectCount));
  std::set<std::string_view> keys;
  for (size_t i = 0; i < Effects().size(); ++i) {
    const EffectEntry& e = Effects()[i];
    EXPECT_EQ(static_cast<size_t>(e.effect), i) << e.key;
    EXPECT_EQ(&EffectInfo(e.effect), &e) << e.key;
    EXPECT_TRUE(keys.insert(e.key).second) << "twice: " << e.key;
  }
  EXPECT_EQ(EffectInfo(Effect::kBacklashDeg).Path(), "plant.backlash_deg");
  EXPECT_EQ(EffectInfo(Effect::kLatencySamples).Pointer(), "/sensors/latency_samples");
}

TEST(EffectTable, LookupByKeyRoundTripsAndAnUnknownKeyListsTheKnownOnes) {
  for (const EffectEntry& e : Effects()) {
    ASSERT_NE(FindEffect(e.key), nullptr) << e.key;
    EXPECT_EQ(FindEffect(e.key)->effect, e.effect) << e.key;
    EXPECT_EQ(EffectOrThrow(e.key, "f", "x").effect, e.effect) << e.key;
  }
  EXPECT_EQ(FindEffect("backlash"), nullptr);
  EXPECT_EQ(FindEffect("plant.backlash_deg"), nullptr);  // keys are without their section
  try {
    EffectOrThrow("backlash", "f", "--effects");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f: --effects: unknown effect 'backlash'; expected one of worm_efficiency, drag_nm, "
              "backlash_deg, deadband_v, supply_v, mass_scale, kt_scale, resistance_scale, "
              "rotor_inertia_scale, damping_scale, latency_samples");
  }
}

TEST(EffectTable, EveryEntryWritesTheMemberItNames) {
  ASSERT_EQ(Expected().size(), Effects().size());
  for (const ByHand& hand : Expected()) {
    const EffectEntry* e = FindEffect(hand.key);
    ASSERT_NE(e, nullptr) << hand.key;
    SCOPED_TRACE(hand.key);
    const double level = e->prior.max;  // never the default
    PlantEffects plant, plant_by_hand;
    SensorConfig sensors, sensors_by_hand;
    SetEffect(e->effect, level, plant, sensors);
    hand.write(plant_by_hand, sensors_by_hand, level);
    EXPECT_TRUE(Members(plant, sensors) == Members(plant_by_hand, sensors_by_hand));
    EXPECT_EQ(EffectValue(e->effect, plant, sensors), Vec3::Constant(level));
    if (e->per_joint()) {  // one value per joint lands on its joint
      const Vec3 joints(e->prior.min, 0.5 * (e->prior.min + e->prior.max), e->prior.max);
      PlantEffects per_joint;
      SetEffect(e->effect, joints, per_joint);
      EXPECT_EQ(EffectValue(e->effect, per_joint, sensors), joints);
    } else {
      EXPECT_THROW(SetEffect(e->effect, Vec3::Ones(), plant), std::logic_error);
    }
  }
}

TEST(EffectTable, PriorRangesSitInsideThePhysicalOnesInsideTheLegalOnes) {
  for (const EffectEntry& e : Effects()) {
    SCOPED_TRACE(e.key);
    EXPECT_LE(e.legal.min, e.physical.min);
    EXPECT_LE(e.physical.min, e.prior.min);
    EXPECT_LT(e.prior.min, e.prior.max);
    EXPECT_LE(e.prior.max, e.physical.max);
    EXPECT_LE(e.physical.max, e.legal.max);
    EXPECT_TRUE(e.legal.Contains(e.off));
    if (e.whole()) {
      for (double v : {e.legal.min, e.legal.max, e.prior.min, e.prior.max, e.physical.min,
                       e.physical.max, e.off}) {
        EXPECT_EQ(v, std::floor(v));
      }
    }
  }
}

TEST(EffectTable, OffIsTheDefaultAndSetAllOffKeepsWhatIsOutsideTheTable) {
  const PlantEffects ideal;
  const SensorConfig ideal_sensors;
  PlantEffects plant;
  SensorConfig sensors;
  plant.disturbances = {TorquePulse{1, 0.5, 0.2, 40.0}};
  plant.payload_attach_at = 2.0;
  sensors.encoder_bits = 14;
  for (const EffectEntry& e : Effects()) SetEffect(e.effect, e.prior.max, plant, sensors);
  SetAllOff(plant, sensors);
  PlantEffects expected = ideal;
  expected.disturbances = plant.disturbances;
  expected.payload_attach_at = 2.0;
  SensorConfig expected_sensors = ideal_sensors;
  expected_sensors.encoder_bits = 14;
  EXPECT_TRUE(Members(plant, sensors) == Members(expected, expected_sensors));
  for (const EffectEntry& e : Effects()) {
    const std::optional<Vec3> off = EffectValue(e.effect, ideal, ideal_sensors);
    if (e.optional()) {
      EXPECT_FALSE(off.has_value()) << e.key;
    } else {
      EXPECT_EQ(off, Vec3::Constant(e.off)) << e.key;
    }
  }
}

// For a member that may be absent, `off` is what absence means on the shipped arm.
TEST(EffectTable, AbsentMeansTheMjcfsDragAndTheNominalSupply) {
  const PlantParameters arm = ReadPlantParameters(*LoadModel(testing::ModelPath()));
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_EQ(arm.motors[i].frictionloss, EffectInfo(Effect::kDragNm).off) << "q" << i + 1;
    EXPECT_EQ(arm.motors[i].voltage_limit, EffectInfo(Effect::kSupplyV).off) << "q" << i + 1;
  }
}

TEST(EffectTable, CheckLevelNamesTheLegalRange) {
  EXPECT_NO_THROW(CheckLevel(Effect::kBacklashDeg, 10.0, "f", "--level"));
  EXPECT_THROW(CheckLevel(Effect::kBacklashDeg, std::nan(""), "f", "--level"), InputError);
  try {
    CheckLevel(Effect::kBacklashDeg, 10.5, "f", "--level");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f: --level: expected a number in [0, 10] deg, got 10.5");
  }
  try {
    CheckLevel(Effect::kLatencySamples, 1.5, "f", "--level");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f: --level: expected a whole number in [0, 20] samples, got 1.5");
  }
  PlantEffects plant;
  SensorConfig sensors;
  EXPECT_THROW(SetEffect(Effect::kBacklashDeg, 10.5, plant, sensors), std::logic_error);
}

// A scenario with `effect` at `value` (a number for every joint), parsed.
Scenario ScenarioWith(const EffectEntry& e, const nlohmann::json& value) {
  nlohmann::json s = {
      {"model", testing::ModelPath().string()},
      {"duration", 1},
      {"initial_pose", {90, 120, 90}},
      {"sensors", {{"mode", "realistic"}}},
      {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {90, 120, 90}}}}}}}};
  s[std::string(EffectSectionKey(e.section))][std::string(e.key)] = value;
  return ParseScenario(s, "s.json", testing::SourceDir());
}

TEST(EffectTable, TheScenarioReaderAcceptsTheLegalRangeAndNoMore) {
  for (const EffectEntry& e : Effects()) {
    SCOPED_TRACE(e.key);
    for (double v : {e.legal.min, e.legal.max}) {
      const nlohmann::json value =
          e.whole() ? nlohmann::json(static_cast<long long>(v)) : nlohmann::json(v);
      const Scenario s = ScenarioWith(e, value);
      EXPECT_EQ(EffectValue(e.effect, s.plant, s.sensors), Vec3::Constant(v));
    }
    const double above = e.legal.max + 1.0;
    const nlohmann::json value =
        e.whole() ? nlohmann::json(static_cast<long long>(above)) : nlohmann::json(above);
    try {
      ScenarioWith(e, value);
      FAIL() << "accepted " << above;
    } catch (const InputError& error) {
      const std::string m = error.what();
      EXPECT_NE(m.find(e.Path()), std::string::npos) << m;
      EXPECT_NE(m.find(FormatRange(e.legal.min, e.legal.max, e.whole() ? "" : std::string(e.unit))),
                std::string::npos)
          << m;
    }
  }
}

// campaigns/real-arm-prior.json draws every effect across its prior range: per joint or for the
// whole arm, uniform over [min, max], or a choice of every whole number in it.
TEST(EffectTable, ThePriorCampaignDrawsEveryEffectOverItsPriorRange) {
  const nlohmann::json campaign =
      ReadJsonFile(testing::SourceDir() / "campaigns/real-arm-prior.json");
  std::set<Effect> drawn;
  for (const auto& [pointer, distribution] : campaign["vary"].items()) {
    const size_t slash = pointer.find('/', 1);
    const std::string section = pointer.substr(1, slash - 1);
    const std::string key = pointer.substr(slash + 1, pointer.find('/', slash + 1) - slash - 1);
    const EffectEntry* e = FindEffect(key);
    if (e == nullptr) continue;  // not an effect of the arm (sensor noise)
    SCOPED_TRACE(pointer);
    EXPECT_EQ(section, EffectSectionKey(e->section));
    drawn.insert(e->effect);
    if (e->whole()) {
      nlohmann::json every = nlohmann::json::array();
      for (double d = e->prior.min; d <= e->prior.max; d += 1.0)
        every.push_back(static_cast<long long>(d));
      EXPECT_EQ(distribution["choice"], every);
    } else {
      EXPECT_EQ(distribution["uniform"], nlohmann::json({e->prior.min, e->prior.max}));
    }
  }
  EXPECT_EQ(drawn.size(), Effects().size());
}

// The numbers of a docs table cell: "[0.2, 1]" -> {0.2, 1}; "0.5–3°" -> {0.5, 3}.
std::vector<double> Numbers(const std::string& cell) {
  std::vector<double> numbers;
  for (size_t i = 0; i < cell.size();) {
    const bool starts = std::isdigit(static_cast<unsigned char>(cell[i])) != 0;
    if (!starts) {
      ++i;
      continue;
    }
    size_t used = 0;
    numbers.push_back(std::stod(cell.substr(i), &used));
    i += used;
  }
  return numbers;
}

// The cells of the row of a markdown table in `file` whose cell `column` is `name` or lists it
// ("`a`, `b`").
std::vector<std::string> Row(const std::string& file, size_t column, const std::string& name) {
  std::ifstream in(testing::SourceDir() / file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, '|');) {
      const size_t a = cell.find_first_not_of(' ');
      cells.push_back(a == std::string::npos ? ""
                                             : cell.substr(a, cell.find_last_not_of(' ') - a + 1));
    }
    if (cells.size() <= column) continue;
    std::stringstream items(cells[column]);
    for (std::string item; std::getline(items, item, ',');) {
      const size_t first = item.find_first_not_of(' ');
      if (first != std::string::npos && item.substr(first) == name) return cells;
    }
  }
  return {};
}

// A range as a docs cell gives it: its two ends, or every whole number of it.
std::vector<double> RangeNumbers(const EffectRange& r, bool whole, bool grid) {
  if (!grid || !whole) return {r.min, r.max};
  std::vector<double> every;
  for (double d = r.min; d <= r.max; d += 1.0) every.push_back(d);
  return every;
}
std::vector<double> PriorNumbers(const EffectEntry& e, bool grid) {
  return RangeNumbers(e.prior, e.whole(), grid);
}

// The docs' tables of the effects give the table's numbers.
TEST(EffectTable, TheDocsGiveTheTablesRanges) {
  for (const EffectEntry& e : Effects()) {
    SCOPED_TRACE(e.key);
    const std::string key = "`" + std::string(e.key) + "`";
    const std::string path = "`" + e.Path() + "`";
    if (e.section == EffectSection::kPlant) {
      // | key | unit | off | legal | plausible | meaning |
      const std::vector<std::string> row = Row("scenarios/README.md", 1, key);
      ASSERT_GE(row.size(), 6u);
      EXPECT_EQ(Numbers(row[4]), (std::vector<double>{e.legal.min, e.legal.max})) << row[4];
      EXPECT_EQ(Numbers(row[5]), PriorNumbers(e, false)) << row[5];
    }
    // | effect | key | off | prior range | what physics allows | source of the ranges |
    const std::vector<std::string> models = Row("models/README.md", 2, path);
    ASSERT_GE(models.size(), 6u);
    EXPECT_EQ(Numbers(models[4]), PriorNumbers(e, false)) << models[4];
    EXPECT_EQ(Numbers(models[5]), RangeNumbers(e.physical, e.whole(), false)) << models[5];
    // | key | scenario key | off | low | high |
    const std::vector<std::string> study = Row("bench/sensitivity/README.md", 1, key);
    ASSERT_GE(study.size(), 6u);
    EXPECT_EQ(Numbers(study[3]).at(0), e.off) << study[3];
    EXPECT_EQ(Numbers(study[4]), std::vector<double>{e.prior.min}) << study[4];
    EXPECT_EQ(Numbers(study[5]), std::vector<double>{e.prior.max}) << study[5];
    // | parameter | scenario key | prior | searched (default: physics) | ... |, for the fitted
    // effects only
    const std::vector<std::string> fit = Row("bench/identify/README.md", 2, path);
    if (!fit.empty()) {
      EXPECT_EQ(Numbers(fit[3]), PriorNumbers(e, true)) << fit[3];
      EXPECT_EQ(Numbers(fit[4]), RangeNumbers(e.physical, e.whole(), true)) << fit[4];
    }
  }
}

}  // namespace
}  // namespace eodbench
