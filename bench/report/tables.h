#ifndef EODBENCH_BENCH_REPORT_TABLES_H_
#define EODBENCH_BENCH_REPORT_TABLES_H_

#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench/metrics/metrics.h"
#include "bench/metrics/tool_metrics.h"
#include "bench/report/claims.h"
#include "bench/report/paper.h"
#include "bench/runner/provenance.h"
#include "bench/runner/simulation.h"
#include "controllers/common/parameters.h"

namespace eodbench {

struct PreparedScenario;  // bench/runner/experiment.h

// What a section of the tables reports. kPaper: scenarios that stand for the paper's
// experiments (their "paper" key names one of paper.json's), set beside its Tables 4-9 and
// judged by its claims. kPrecision: scenarios the paper has no table for, judged after the
// transient (steady RMSE, limit cycles, knocks) by the precision claims.
enum class SectionKind { kPaper, kPrecision };

std::string_view SectionKindName(SectionKind kind);  // "paper", "precision"

// Where a section's controller takes its parameters from, recorded in tables.json and tables.md.
// set: "scenario" (no file: the law's defaults, then each scenario's own "controllers" gains),
// "--params" (TablesOptions::params, in every section) or "protocol:<profile>" (a set of
// `eodbench protocol`, tables --params-set).
struct ParamsSource {
  std::string set = "scenario";
  std::optional<std::filesystem::path> file;  // applied after the scenario's gains
};

struct TablesSection {
  std::string title;
  SectionKind kind = SectionKind::kPaper;
  std::vector<std::filesystem::path> scenarios;  // in report order
  // The plant profile whose tuned gains this section runs with (tables --params-set): "ideal" or
  // "real-arm" for the default sections; empty for the --scenarios section unless given.
  std::string profile{};
  // Per controller, a parameter file for this section only (before TablesOptions::params, which
  // wins): a protocol set's.
  std::map<std::string, ParamsSource> params{};
};

struct TablesOptions {
  std::vector<TablesSection> sections;
  std::vector<std::string> controllers;         // in report order
  int jobs = 1;                                 // worker threads; results do not depend on it
  std::optional<std::filesystem::path> traces;  // also write <name>-<controller>.csv here
  // A --params file per controller (as `eodbench run --params` reads), applied in every scenario
  // after the scenario's own overrides.
  std::map<std::string, std::filesystem::path> params;
};

// The sections `eodbench tables` reports by default: the paper's experiments on the ideal plant
// (scenarios/exp1-3, profile "ideal"), the same on the real-arm profile (scenarios/real-arm/,
// "real-arm"), and the precision suite (scenarios/precision/, which runs on the real arm:
// "real-arm"); paths under `scenarios`.
std::vector<TablesSection> DefaultSections(const std::filesystem::path& scenarios);

// One scenario x controller of the tables.
struct TableRun {
  std::string scenario;
  std::string controller;
  RunStatus status = RunStatus::kOk;
  double failure_time = 0.0;  // s, when diverged
  std::string failure_reason;
  std::vector<JointMetrics> joints;  // empty when diverged
  std::optional<ToolMetrics> tool;   // at the gripper; none when diverged
  ParameterList parameters;          // as run
  // Wall clock, not reproducible: timing.json only.
  double wall_seconds = 0.0;
  double update_ns_mean = 0.0;
  double update_ns_max = 0.0;
};

// The paper's IAE column against its RMSE column: IAE = sqrt(10) x RMSE in `agreeing` of
// `pairs` cells, to `tolerance` (relative).
struct PaperIaeNote {
  struct Exception {
    std::string experiment;
    std::string controller;
    int joint = 0;
    double rmse = 0.0;
    double iae = 0.0;
  };
  int pairs = 0;
  int agreeing = 0;
  double tolerance = 5e-4;
  std::vector<Exception> exceptions;
};

// How well our RMSE matches the paper's, over the whole run and over the first 10 s: per
// controller x experiment row, sum over the joints of log²(ours / paper).
struct PaperWindowNote {
  struct Row {
    std::string experiment;
    std::string controller;
    double whole_run = 0.0;
    double first_10s = 0.0;
  };
  std::vector<Row> rows;
  double whole_run = 0.0;  // over every row
  double first_10s = 0.0;
};

// A section's scenarios (indices into Tables::scenarios) and the claims judged on them.
struct SectionResult {
  std::string title;
  SectionKind kind = SectionKind::kPaper;
  std::vector<size_t> scenarios;
  std::vector<ClaimVerdict> claims;           // on our runs
  std::vector<ClaimVerdict> claims_on_paper;  // on the paper's own numbers (kPaper only)
  std::vector<ParamsSource> params{};         // per controller, in Tables::controllers' order
};

// Everything `eodbench tables` reports, as values; tables.json and tables.md render it.
struct Tables {
  std::vector<std::string> scenarios;     // names, in report order
  std::vector<std::string> papers;        // per scenario: the paper experiment it stands for, or ""
  std::vector<std::string> descriptions;  // per scenario: its "description"
  std::vector<std::string> controllers;   // in report order
  std::vector<TableRun> runs;             // scenario-major: runs[s * controllers + c]
  std::vector<SectionResult> sections;
  PaperTables paper;
  PaperIaeNote paper_iae_note;
  PaperWindowNote paper_window_note;
  std::vector<FileDigest> inputs;  // every scenario, model and --params file read, once each
  int jobs = 1;                    // timing.json only
  double physics_steps = 0.0;      // timing.json only
  double wall_seconds = 0.0;       // timing.json only

  const TableRun& Run(size_t scenario, size_t controller) const {
    return runs[scenario * controllers.size() + controller];
  }
};

// Where `controller` takes its parameters from in `section`: TablesOptions::params, else the
// section's own, else the scenario's.
ParamsSource SectionParams(const TablesOptions& options, const TablesSection& section,
                           const std::string& controller);

// Runs every scenario with every controller on `jobs` threads (one plant and mjData per job)
// and collects the results in a fixed order, so the output is identical for any number of
// jobs. With `traces`, each run's trace CSV is written as soon as that run ends. InputError
// for a bad scenario or controller, or two scenarios with one name, before anything runs.
Tables BuildTables(const TablesOptions& options, const PaperTables& paper);

// The same with the sections' scenarios already prepared (`prepared`, in section order).
Tables BuildTables(const TablesOptions& options, const PaperTables& paper,
                   const std::vector<PreparedScenario>& prepared);

// Our runs of `scenarios` (indices) as scores for the claims, keyed by each scenario's paper
// experiment (`by_paper`) or by its name.
ScoreTable RunScores(const Tables& tables, const std::vector<size_t>& scenarios, bool by_paper);

// The paper's IAE = sqrt(10) x RMSE pattern.
PaperIaeNote MakePaperIaeNote(const PaperTables& paper);

// Our RMSE against the paper's, whole run and first 10 s, over the first kPaper section (needs
// tables.runs, .papers, .sections and .paper).
PaperWindowNote MakePaperWindowNote(const Tables& tables);

// tables.json: {"scenarios", "controllers", "paper_of": {"<scenario>": "exp1" or null},
// "experiments": {"<scenario>": {"pid": {"status", "joints" (every metric of
// bench/metrics/metrics.h, segments and pulses included), "parameters"} or {"status":
// "diverged", "failure": {"time", "reason"}, "joints": null}}}, "sections": [{"title", "kind",
// "scenarios", "params": {"<controller>": {"set", "file" (absent for "scenario")}}, "claims",
// "claims_on_paper_numbers"}], "paper", "paper_iae_note", "paper_window_note", "metrics" (the
// unit and meaning of every metric key in the file, MetricUnitsJson), "provenance"
// (bench/runner/provenance.h)}. docs/formats.md and docs/schemas/tables.schema.json describe
// every key. Reproducible bit for bit by the same build: "provenance" names
// the build (its git describe).
nlohmann::json TablesJson(const Tables& tables);

// timing.json: wall clock of the runs and of the whole command (not reproducible).
nlohmann::json TimingJson(const Tables& tables);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_REPORT_TABLES_H_
