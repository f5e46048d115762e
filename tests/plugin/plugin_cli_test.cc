// A law from outside the tree, loaded with --plugin, works like a built-in in every verb and
// gives the numbers of the same law compiled in; broken plugins are refused by name.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/catalog/control_laws.h"
#include "bench/runner/experiment.h"
#include "examples/my_controller/src/sliding_mode.h"
#include "tests/bench/test_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;

const std::string kPlugin = EODBENCH_EXAMPLE_PLUGIN;

std::string WithPlugin(const std::string& arguments) {
  return "--plugin " + kPlugin + " " + arguments;
}

class PluginCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchFolder(std::string("plugin_cli_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PluginCli, RunGivesTheNumbersOfTheSameLawCompiledIn) {
  const testing::Outcome r = Eodbench(WithPlugin("run --scenario " + testing::RepoScenario("exp2") +
                                                 " --controller smc --out " + dir_.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir_ / "exp2-smc.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  // The same sources compiled into this test, as a law of its catalog.
  if (FindInCatalog("smc") == nullptr) {
    AppendToCatalog({{MakeControlLaw<my_controller::SlidingModeController>("in-tree copy"), {}}});
  }
  const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp2"));
  const ExperimentRun run = RunExperiment(prepared, "smc");
  EXPECT_EQ(report["metrics"].dump(), run.report["metrics"].dump());
  EXPECT_EQ(report["status"], "ok");
}

TEST_F(PluginCli, TablesListItsRowAndTuneSearchesItsBox) {
  testing::Outcome r = Eodbench(WithPlugin("tables --controllers pid smc --out " + dir_.string() +
                                           " --scenarios " + testing::RepoScenario("exp2")));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir_ / "tables.json");
  const nlohmann::json tables = nlohmann::json::parse(in);
  ASSERT_TRUE(tables["experiments"]["exp2"].contains("smc"));
  EXPECT_EQ(tables["experiments"]["exp2"]["smc"]["status"], "ok");
  std::ifstream md(dir_ / "tables.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| smc |"), std::string::npos);

  r = Eodbench(
      WithPlugin("tune --controller smc --budget 4 --scenario " + testing::RepoScenario("exp2")));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"lambda\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"k\""), std::string::npos) << r.output;
}

// tune --out writes a --params file; tables --params runs the plugin with it in every scenario,
// with the numbers of the same law compiled in and given the same file.
TEST_F(PluginCli, TablesRunTheTunedParametersOfTune) {
  const fs::path tuned = dir_ / "smc.json";
  testing::Outcome r =
      Eodbench(WithPlugin("tune --controller smc --budget 6 --scenario " +
                          testing::RepoScenario("exp2") + " --out " + tuned.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream tuned_in(tuned);
  const nlohmann::json values = nlohmann::json::parse(tuned_in);
  r = Eodbench(WithPlugin("tables --controllers pid smc --params smc=" + tuned.string() +
                          " --out " + (dir_ / "t").string() + " --scenarios " +
                          testing::RepoScenario("exp1") + " " + testing::RepoScenario("exp2")));
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir_ / "t" / "tables.json");
  const nlohmann::json tables = nlohmann::json::parse(in);
  for (const char* experiment : {"exp1", "exp2"}) {
    const nlohmann::json& run = tables["experiments"][experiment]["smc"];
    for (const auto& [name, value] : values.items())
      EXPECT_EQ(run["parameters"][name], value) << name;
  }
  if (FindInCatalog("smc") == nullptr) {
    AppendToCatalog({{MakeControlLaw<my_controller::SlidingModeController>("in-tree copy"), {}}});
  }
  const ExperimentRun in_tree = RunExperiment(PrepareScenario(testing::ScenarioPath("exp2")),
                                              {.law = "smc", .params_file = tuned});
  EXPECT_EQ(tables["experiments"]["exp2"]["smc"]["joints"].dump(),
            in_tree.report["metrics"]["joints"].dump());
}

// The plugin's box, changed from the command line: the report shows the box searched, and a
// value that ends on a bound is warned about.
TEST_F(PluginCli, TuneTakesBoundsAndStartsAndWarnsOnABound) {
  const testing::Outcome r =
      Eodbench(WithPlugin("tune --controller smc --budget 4 --scenario " +
                          testing::RepoScenario("exp2") + " --bound lambda=2:3 --start lambda=3"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"upper\": 3.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tune: warning: lambda = 3 is on the upper bound of its box [2, 3]"),
            std::string::npos)
      << r.output;
}

TEST_F(PluginCli, ConformPassesAndThePluginPathVariableLoadsItToo) {
  testing::Outcome r = Eodbench(WithPlugin("conform"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("| smc | allocation | pass |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("every check passed"), std::string::npos) << r.output;
  r = Eodbench("run --scenario " + testing::RepoScenario("exp2") + " --controller smc",
               "EODBENCH_PLUGIN_PATH=" + kPlugin);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("exp2-smc: ok"), std::string::npos) << r.output;
}

// A law whose signal table leaves a unit blank would head its trace column `blank_unit.error1[]`:
// a verb that builds it refuses it (exit 2, one line naming the library, the law and the signal,
// nothing written), and conform's signals check fails on it.
TEST_F(PluginCli, ALawWithABlankSignalUnitIsRefused) {
  const std::string library = BAD_PLUGIN_blank_unit;
  testing::Outcome r =
      Eodbench("--plugin " + library + " run --scenario " + testing::RepoScenario("exp2") +
               " --controller blank_unit --out " + (dir_ / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(library + ": law 'blank_unit': signal error1: its unit is empty"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  r = Eodbench("--plugin " + library + " conform --controller blank_unit");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("| blank_unit | signals | FAIL | signal error1: its unit is empty"),
            std::string::npos)
      << r.output;
}

// One library named through EODBENCH_PLUGIN_PATH and --plugin (here with two spellings of
// its path) is loaded once, not refused as a second law of the same name.
TEST_F(PluginCli, ThePluginNamedTwiceIsLoadedOnce) {
  const fs::path library(kPlugin);
  const std::string other_spelling = (library.parent_path() / "." / library.filename()).string();
  const testing::Outcome r =
      Eodbench("--plugin " + other_spelling + " run --scenario " + testing::RepoScenario("exp2") +
                   " --controller smc --out " + dir_.string(),
               "EODBENCH_PLUGIN_PATH=" + kPlugin);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("exp2-smc: ok"), std::string::npos) << r.output;
}

// A folder or a FIFO given as a plugin is named for what it is, not "no such file"; the FIFO is
// not opened (that would block).
TEST_F(PluginCli, AFolderOrAFifoIsNamedForWhatItIs) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo.so").c_str(), 0600), 0);
  for (const auto& [path, found] : {std::pair{dir_, std::string("found a folder")},
                                    std::pair{dir_ / "fifo.so", std::string("found a FIFO")}}) {
    const testing::Outcome r = Eodbench("--plugin " + path.string() + " list");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(
        r.output.find(path.string() + ": --plugin: expected a shared library (.so), " + found),
        std::string::npos)
        << r.output;
  }
}

struct BadPlugin {
  std::string name;
  std::string library;  // "" = a text file pretending to be one
  std::string expected;
};

void PrintTo(const BadPlugin& c, std::ostream* os) { *os << c.name; }

class BadPluginTest : public ::testing::TestWithParam<BadPlugin> {};

TEST_P(BadPluginTest, ExitsTwoWithOneLineNamingTheLibrary) {
  const BadPlugin& c = GetParam();
  std::string library = c.library;
  const fs::path dir = testing::ScratchFolder("bad_plugin_" + c.name);
  if (library.empty()) {
    library = testing::WriteText(dir / "fake.so", "not an ELF file\n").string();
  }
  const testing::Outcome r =
      Eodbench("--plugin " + library + " run --scenario " + testing::RepoScenario("exp2") +
               " --controller pid --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(library), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Libraries, BadPluginTest,
    ::testing::Values(
        BadPlugin{"NotALibrary", "", "cannot load it"},
        BadPlugin{"MissingSymbol", BAD_PLUGIN_missing_symbol, "no eodbench_plugin_v1"},
        BadPlugin{"WrongAbi", BAD_PLUGIN_abi, "built for plugin ABI 99"},
        BadPlugin{"DuplicateName", BAD_PLUGIN_duplicate, "a second law called 'pid'"},
        BadPlugin{"ThrowingRegistration", BAD_PLUGIN_throws, "registration threw"},
        BadPlugin{"NoLaws", BAD_PLUGIN_empty, "registered no control law"},
        BadPlugin{"StartOutsideItsBox", BAD_PLUGIN_bad_start,
                  "law 'pid_copy', tuning box: 'kp': expected a start in [10, 3000], got 0"},
        BadPlugin{"NoSuchFile", "/nonexistent/libnothing.so", "no such file"},
        BadPlugin{"NameWithAPath", BAD_PLUGIN_path_name,
                  "law name 'a/../../../../x': expected 1 to 64 letters, digits, '_', '.' or '-' "
                  "(not first)"},
        BadPlugin{"NameWithALineBreak", BAD_PLUGIN_line_break_name,
                  "law name 'pid\\x0Acopy': expected 1 to 64"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace eodbench
