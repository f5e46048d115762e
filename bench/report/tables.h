#ifndef EODBENCH_BENCH_REPORT_TABLES_H_
#define EODBENCH_BENCH_REPORT_TABLES_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace eodbench {

struct TablesOptions {
  std::vector<std::filesystem::path> scenarios;  // in report order (exp1, exp2, exp3)
  std::vector<std::string> controllers;          // in report order
  int jobs = 1;                                  // worker threads; results do not depend on it
  std::optional<std::filesystem::path> traces;   // also write <exp>-<controller>.csv here
};

// Runs every scenario with every controller on `jobs` threads (one plant and mjData per
// job) and collects the results in a fixed order, so the output is identical for any
// number of jobs. Returns the tables.json document:
//   {"experiments": {"exp1": {"pid": {"status": .., "joints": [..], "control": ..}, ..}, ..},
//    "paper": <reports/paper.json>, "claims": [..], "paper_iae_note": {..},
//    "timing": {..}}
// InputError for a bad scenario or controller, before anything runs.
nlohmann::json BuildTables(const TablesOptions& options, const nlohmann::json& paper);

// The tables in the layout of the paper's Tables 4-9, ours beside the paper's, with the
// IAE note, the claims table and the further metrics, as Markdown.
std::string TablesMarkdown(const nlohmann::json& tables);

// The paper's claims of its section VI, evaluated on a results document of the shape of
// "experiments" above (the paper's own numbers can be fed in the same shape).
nlohmann::json EvaluateClaims(const nlohmann::json& experiments);

// The paper's values in the "experiments" shape, for EvaluateClaims.
nlohmann::json PaperAsExperiments(const nlohmann::json& paper);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_REPORT_TABLES_H_
