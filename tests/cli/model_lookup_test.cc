// A scenario without "model", outside scenarios/, finds the arm in eodbench's data folder; and
// --model replaces a scenario's own model.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

std::string ScenarioWithout(const std::string& key, const std::string& extra = "") {
  nlohmann::json scenario = nlohmann::json::parse(testing::ScenarioWith(extra));
  scenario.erase(key);
  return scenario.dump();
}

TEST(ModelLookup, AScenarioWithoutModelFindsTheArmInTheDataFolder) {
  const fs::path dir = testing::ScratchFolder("model_lookup");
  const fs::path scenario = testing::WriteText(dir / "mine.json", ScenarioWithout("model"));
  // The data folder named explicitly, as an installed eodbench finds its share/eodbench.
  const testing::Outcome r = Eodbench(
      "run --controller pid --scenario " + scenario.string() + " --out " + (dir / "out").string(),
      "EODBENCH_DATA_DIR=" + std::string(build_paths::SourceDir()));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("mine-pid: ok"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(ModelLookup, ModelFlagReplacesTheScenariosModel) {
  const fs::path dir = testing::ScratchFolder("model_flag");
  const fs::path scenario =
      testing::WriteText(dir / "mine.json", testing::ScenarioWith("\"model\": \"no/such.xml\""));
  testing::Outcome r = Eodbench("run --controller pid --scenario " + scenario.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no/such.xml"), std::string::npos) << r.output;
  r = Eodbench("run --controller pid --scenario " + scenario.string() + " --model " +
               std::string(build_paths::SourceDir()) + "/models/eod3.xml");
  EXPECT_EQ(r.code, 0) << r.output;
  r = Eodbench("tables --controllers pid --scenarios " + scenario.string() + " --out " +
               (dir / "out").string() + " --model " + (dir / "missing.xml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.xml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eodbench
