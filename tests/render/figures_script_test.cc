// scripts/figures.py (the paper's figures from traces and tables) writes every expected file,
// the same bytes each time, drops only the bar charts without tables, and refuses a bad trace
// without writing anything. Each run of the script costs seconds (matplotlib), so a test asks
// only for the figures and formats its check is about (--figures, --formats), and the one full
// run that is made twice, to compare the bytes, is also the one whose files are counted.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bench/io/files.h"
#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"
#include "tests/render/render_test_support.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

// The one Python (scripts/python.sh: EODBENCH_PYTHON, else /usr/bin/python3), as a command.
std::string Python() {
  return "bash " + std::string(build_paths::SourceDir()) + "/scripts/python.sh";
}

// Found, not imported (that would cost a third of a second in every test): a matplotlib that
// is there but cannot be imported fails the tests, with the script's message.
bool HaveMatplotlib() {
  static const bool have =
      std::system((Python() +
                   " -c 'import importlib.util as u, sys; "
                   "sys.exit(not (u.find_spec(\"matplotlib\") and u.find_spec(\"numpy\")))' "
                   ">/dev/null 2>&1")
                      .c_str()) == 0;
  return have;
}

std::set<std::string> Files(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

// The files of a run in `extensions` (all of figures.py's formats by default).
std::set<std::string> Expected(const std::string& experiment, bool gains, bool bars,
                               const std::vector<std::string>& extensions = {".png", ".svg"}) {
  std::set<std::string> names;
  std::vector<std::string> figures = {"positions",   "velocities", "errors",
                                      "errors-zoom", "voltages",   "steady"};
  if (gains) figures.push_back("gains");
  if (bars) figures.push_back("bars");
  for (const std::string& figure : figures) {
    for (const std::string& extension : extensions)
      names.insert(experiment + "-" + figure + extension);
  }
  return names;
}

// Two controllers' traces of one short run, made once per test binary; the "abftsmc" one
// carries adaptive gains.
struct ShortTraces {
  std::string pid, abftsmc;
};

const ShortTraces& Traces() {
  static const ShortTraces traces = [] {
    const Scenario scenario = testing::ShortScenario(0.5);
    const ModelPtr model = LoadModel(scenario.model);
    Trace trace = testing::RunReplay(scenario, *model).trace;
    ShortTraces csv;
    csv.pid = TraceCsv(trace, "pid");
    for (const auto& [family, unit] :
         {std::pair{"alpha_hat", "1/s"}, std::pair{"beta_hat", "rad^(1-delta)/s"},
          std::pair{"eta_hat", "1/s"}, std::pair{"k_hat", "rad/s^2"}}) {
      for (int j = 1; j <= 3; ++j) {
        trace.signal_names.push_back(family + std::to_string(j));
        trace.signal_units.push_back(unit);
      }
    }
    trace.signals.assign(trace.rows() * trace.signal_names.size(), 0.0);
    for (size_t row = 0; row < trace.rows(); ++row) {
      for (size_t k = 0; k < trace.signal_names.size(); ++k) {
        trace.signals[row * trace.signal_names.size() + k] = 1.0 + k + trace.t[row];
      }
    }
    csv.abftsmc = TraceCsv(trace, "abftsmc");
    return csv;
  }();
  return traces;
}

class FiguresScript : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HaveMatplotlib()) {
      GTEST_SKIP() << "the one Python (scripts/python.sh) has no matplotlib: apt-get install -y "
                      "--no-install-recommends python3-matplotlib";
    }
    dir_ = testing::FreshFolder("figures");
    WriteFileAtomically(dir_ / "traces" / "short-pid.csv", Traces().pid);
    WriteFileAtomically(dir_ / "traces" / "short-abftsmc.csv", Traces().abftsmc);
    WriteFileAtomically(dir_ / "tables.json", Tables(""));
    // What `eodbench tables` records of an ABFTSMC run: its parameters, so its gains' bounds.
    WriteFileAtomically(
        dir_ / "tables-with-parameters.json",
        Tables(R"(, "parameters": {"alpha0": 5, "beta0": 1.5, "eta0": [0.5, 0.5, 0.4],
                                   "k0": 12, "gain_min_factor": 0.1, "gain_max_factor": 10})"));
  }
  // A tables.json with experiment "short", its abftsmc entry extended by `abftsmc_extra`.
  static std::string Tables(const std::string& abftsmc_extra) {
    const std::string joint = R"({"rmse_10s": 1.5, "iae_paper": 2.5, "settling_time": null})";
    const std::string joints = "\"joints\": [" + joint + "," + joint + "," + joint + "]";
    return "{\"experiments\": {\"short\": {\"pid\": {" + joints + "}, \"abftsmc\": {" + joints +
           abftsmc_extra + "}}}, \"paper\": {\"short\": {\"rmse\": {\"pid\": [1, 2, 3]}}}}";
  }
  void TearDown() override { fs::remove_all(dir_); }

  testing::Outcome Figures(const std::string& arguments) {
    // The laws' labels and colours come from this build's eodbench (scripts/eodbench_laws.py).
    const std::string command = "EODBENCH=" + std::string(build_paths::EodbenchBinary()) + " " +
                                Python() + " " + std::string(build_paths::SourceDir()) +
                                "/scripts/figures.py --traces " + (dir_ / "traces").string() +
                                " --out " + (dir_ / "out").string() + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    std::string output;
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
  }
  fs::path dir_;
};

// Which figures are drawn does not depend on the format they are saved in (every figure is
// saved in each, RegeneratingWritesTheSameBytes counts them): these runs write SVGs only.
TEST_F(FiguresScript, WithoutTablesOnlyTheBarChartsAreMissing) {
  const testing::Outcome r =
      Figures("--tables " + (dir_ / "absent.json").string() + " --formats svg");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("no bar charts"), std::string::npos) << r.output;
  EXPECT_EQ(Files(dir_ / "out"), Expected("short", true, false, {".svg"})) << r.output;
}

TEST_F(FiguresScript, WithoutGainColumnsThereIsNoGainsFigure) {
  fs::remove(dir_ / "traces" / "short-abftsmc.csv");
  const testing::Outcome r = Figures("--formats svg");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Files(dir_ / "out"), Expected("short", false, false, {".svg"})) << r.output;
}

// Each gain's dashed bounds are named in the SVG: projection-bound-<gain>-lower/upper.
size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The gains figure's SVG alone (--figures gains --formats svg) is all these checks read.
TEST_F(FiguresScript, TheGainsFigureShowsTheProjectionBoundsFromTheTables) {
  const std::string gains_svg = " --figures gains --formats svg";
  const testing::Outcome r =
      Figures("--tables " + (dir_ / "tables-with-parameters.json").string() + gains_svg);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Files(dir_ / "out"), std::set<std::string>{"short-gains.svg"}) << r.output;
  const std::string svg = ReadTextFile(dir_ / "out" / "short-gains.svg");
  for (const char* gain : {"alpha_hat", "beta_hat", "k_hat"}) {
    for (const char* side : {"lower", "upper"}) {
      EXPECT_EQ(Count(svg, std::string("id=\"projection-bound-") + gain + "-" + side + "\""), 1u)
          << gain << " " << side;
    }
  }
  // eta0 differs on joint 3: two pairs of bounds.
  EXPECT_EQ(Count(svg, "id=\"projection-bound-eta_hat-upper\""), 2u);

  // Tables without the run's parameters: the figure, without bounds, and a word about it.
  const testing::Outcome plain = Figures("--tables " + (dir_ / "tables.json").string() + gains_svg);
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_NE(plain.output.find("no projection bounds"), std::string::npos) << plain.output;
  EXPECT_EQ(Count(ReadTextFile(dir_ / "out" / "short-gains.svg"), "projection-bound"), 0u);
}

TEST_F(FiguresScript, MalformedParametersAreExitTwoNamingThem) {
  WriteFileAtomically(dir_ / "bad.json", Tables(R"(, "parameters": {"alpha0": "five", "beta0": 1.5,
      "eta0": 0.5, "k0": 12, "gain_min_factor": 0.1, "gain_max_factor": 10})"));
  const testing::Outcome r = Figures("--tables " + (dir_ / "bad.json").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("experiments.short.abftsmc.parameters.alpha0"), std::string::npos)
      << r.output;
  EXPECT_TRUE(Files(dir_ / "out").empty());
}

// The only full runs (every figure, both formats): the first is also the one that shows that
// every expected figure is written (this test was two, WritesEveryExpectedFigure being the
// other: a third full run for a check these runs make as well).
TEST_F(FiguresScript, RegeneratingWritesTheSameBytes) {
  const std::string tables = "--tables " + (dir_ / "tables-with-parameters.json").string();
  const testing::Outcome r = Figures(tables);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Files(dir_ / "out"), Expected("short", true, true)) << r.output;
  std::map<std::string, std::string> first;
  for (const std::string& name : Files(dir_ / "out"))
    first[name] = ReadTextFile(dir_ / "out" / name);
  fs::remove_all(dir_ / "out");
  ASSERT_EQ(Figures(tables).code, 0);
  ASSERT_EQ(Files(dir_ / "out").size(), first.size());
  for (const auto& [name, bytes] : first) {
    EXPECT_TRUE(ReadTextFile(dir_ / "out" / name) == bytes) << name << " changed";
  }
}

// A plugin's controllers, as many as there are, each get a colour of their own, never one of
// the paper's controllers', and the same one whatever order they come in.
TEST_F(FiguresScript, EveryControllerGetsItsOwnColour) {
  const std::string check =
      "import sys; sys.path.insert(0, '" + std::string(build_paths::SourceDir()) +
      "/scripts'); import figures\n"
      "figures.use_laws(figures.eodbench_laws.read_laws())\n"
      "names = ['law%02d' % i for i in range(40)] + ['pid', 'rcsmc', 'abftsmc', 'ctpd']\n"
      "figures.assign_colours(reversed(names))\n"
      "colours = [figures.colour(n) for n in names]\n"
      "assert len(set(colours)) == len(names), colours\n"
      "assert figures.colour('pid') == '#d62728' and figures.colour('law00') == '#ff7f0e'\n"
      "print('distinct')\n";
  const testing::Outcome r =
      testing::Shell("EODBENCH=" + std::string(build_paths::EodbenchBinary()) + " " + Python() +
                     " -c \"" + check + "\" 2>&1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("distinct"), std::string::npos) << r.output;
}

// The zoomed figures are set by the steady part of the error, never by the slews: on a made-up
// trace with two 20 deg steps, each followed by a slew and then a 0.1 deg limit cycle, the
// windows are each segment's last 2 s (the limit_cycle metric's: from 2 s before its last row)
// and the zoom spans the cycle.
TEST_F(FiguresScript, TheSteadyWindowsAndTheZoomLeaveTheSlewsOut) {
  const std::string check =
      "import sys; sys.path.insert(0, '" + std::string(build_paths::SourceDir()) +
      "/scripts'); import figures, numpy as np\n"
      "t = np.round(np.arange(0, 10.0005, 0.001), 3)\n"
      "qd = np.where(t < 4, 100.0, 120.0)\n"
      "since = t - np.where(t < 4, 0, 4)\n"
      "e = np.where(since < 1.5, 20 * (1 - since / 1.5), 0.1 * np.sin(40 * t))\n"
      "tr = {'t': t, 'qd1': qd, 'q1': qd - e}\n"
      "w = figures.limit_cycle_windows(tr, 1)\n"
      "assert np.allclose(w, [(1.999, 3.999), (8.0, 10.0)]), w\n"
      "low, high = figures.padded_limits(figures.tracking_error(tr, 1)"
      "[figures.after_transients(tr, 1)])\n"
      "assert -0.13 < low < -0.1 and 0.1 < high < 0.13, (low, high)\n"
      "print('steady part only')\n";
  const testing::Outcome r = testing::Shell(Python() + " -c \"" + check + "\" 2>&1");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("steady part only"), std::string::npos) << r.output;
}

// The precision suite's figure: a bar per controller, metric and joint of every scenario of the
// tables' precision section (none where the value is null), the tool's, and each knock's.
TEST_F(FiguresScript, ThePrecisionSuiteHasABarPerValueOfTheTables) {
  const std::string pulse =
      R"("disturbances": [{"start": 0.1, "end": 0.2, "peak_deviation": 0.3}])";
  const auto joint = [&](const std::string& steady, bool knocked) {
    return "{\"rmse_10s\": 1, \"iae_paper\": 2, \"steady_rmse\": " + steady +
           ", \"limit_cycle\": 0.2" + (knocked ? ", " + pulse : std::string()) + "}";
  };
  const std::string run = "{\"joints\": [" + joint("0.1", false) + "," + joint("null", true) + "," +
                          joint("0.05", false) + "], \"tool\": {\"tool_limit_cycle\": 1.5}}";
  WriteFileAtomically(dir_ / "precision.json",
                      "{\"experiments\": {\"short\": {\"pid\": " + run + ", \"abftsmc\": " + run +
                          "}}, \"sections\": [{\"kind\": \"precision\", \"scenarios\": "
                          "[\"short\"]}]}");
  const testing::Outcome r = Figures("--tables " + (dir_ / "precision.json").string() +
                                     " --figures precision-suite --formats svg");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Files(dir_ / "out"), std::set<std::string>{"precision-suite.svg"}) << r.output;
  const std::string svg = ReadTextFile(dir_ / "out" / "precision-suite.svg");
  for (const char* controller : {"pid", "abftsmc"}) {
    const std::string c = controller;
    EXPECT_EQ(Count(svg, "id=\"bar-short-limit_cycle-" + c + "-"), 3u) << c;
    EXPECT_EQ(Count(svg, "id=\"bar-short-steady_rmse-" + c + "-"), 2u) << c;  // q2's is null
    EXPECT_EQ(Count(svg, "id=\"bar-short-steady_rmse-" + c + "-1\""), 0u) << c;
    EXPECT_EQ(Count(svg, "id=\"bar-short-tool_limit_cycle-" + c + "-0\""), 1u) << c;
    EXPECT_EQ(Count(svg, "id=\"bar-short-peak_deviation-" + c + "-0\""), 1u) << c;
  }
  // Without a precision section there is no such figure.
  fs::remove_all(dir_ / "out");
  const testing::Outcome none = Figures("--tables " + (dir_ / "tables.json").string() +
                                        " --figures precision-suite --formats svg");
  ASSERT_EQ(none.code, 0) << none.output;
  EXPECT_TRUE(Files(dir_ / "out").empty());
}

TEST_F(FiguresScript, ABadTraceIsExitTwoNamingItAndWritesNothing) {
  WriteFileAtomically(dir_ / "traces" / "short-rcsmc.csv", "t,qd1\n0,1\n1,2\n");
  const testing::Outcome r = Figures("");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("short-rcsmc.csv"), std::string::npos) << r.output;
  EXPECT_TRUE(Files(dir_ / "out").empty());
}

}  // namespace
}  // namespace eodbench
