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

// Runs the built binary with `arguments` from `cwd` (a folder outside the checkout).
testing::Outcome EodbenchIn(const fs::path& cwd, const std::string& arguments) {
  return testing::Shell("cd " + cwd.string() + " && /usr/bin/timeout -k 5 120 " +
                        std::string(build_paths::EodbenchBinary()) + " 2>&1 < /dev/null " +
                        arguments);
}

// The default inputs of tables (the folder scenarios/), tune (scenarios/exp1.json) and
// identify (the folder scenarios/real-arm, reports/paper.json) are eodbench's own, found
// through the data folder from any current folder: the built binary finds its checkout's. Each
// run is stopped at its first output check (--out is a file), which comes after every input
// was read and checked, so what it refuses is the output, not a default.
TEST(ModelLookup, DefaultInputsAreFoundFromAnyFolder) {
  const fs::path dir = testing::ScratchFolder("default_inputs");
  const fs::path file = testing::WriteText(dir / "a-file", "not a folder\n");
  for (const std::string& command :
       {std::string("tables --controllers pid --out a-file"), std::string("identify --out a-file"),
        std::string("tune --controller pid --budget 1 --out a-file/tuned.json")}) {
    const testing::Outcome r = EodbenchIn(dir, command);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.output;
    EXPECT_EQ(r.output.find("no such"), std::string::npos) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("a-file"), std::string::npos) << command << "\n" << r.output;
  }
  // And one that runs: tune's default scenario, one simulation.
  const testing::Outcome r = EodbenchIn(dir, "tune --controller pid --budget 1 --out tuned.json");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "tuned.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace eodbench
