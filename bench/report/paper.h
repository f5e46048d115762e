#ifndef EODBENCH_BENCH_REPORT_PAPER_H_
#define EODBENCH_BENCH_REPORT_PAPER_H_

#include <array>
#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/metrics/metric_table.h"
#include "controllers/common/types.h"

namespace eodbench {

// The controllers of the paper's tables, in its order.
inline constexpr std::array<const char*, 3> kPaperControllers = {"pid", "rcsmc", "abftsmc"};

// One value per joint, q1..q3; an empty settling time is the paper's dash (never settled).
using PaperRow = std::array<std::optional<double>, kJoints>;

// One experiment's two tables of the paper (settling time; RMSE and IAE), per controller of
// kPaperControllers.
struct PaperExperiment {
  std::string name;                               // "exp1"
  int table_settling = 0;                         // the paper's table numbers, e.g. 4
  int table_errors = 0;                           // e.g. 5
  std::map<std::string, PaperRow> settling_time;  // s
  std::map<std::string, PaperRow> rmse;           // deg, never empty
  std::map<std::string, PaperRow> iae;            // deg s, never empty
};

// A column of the paper's tables and the metric of ours it is set beside: its settling time,
// and its RMSE and IAE, which are our 10 s window's (an inference, reports/README.md).
struct PaperColumn {
  Metric metric;
  const std::map<std::string, PaperRow> PaperExperiment::*table;
};
inline constexpr PaperColumn kPaperColumns[] = {
    {Metric::kSettlingTime, &PaperExperiment::settling_time},
    {Metric::kRmse10s, &PaperExperiment::rmse},
    {Metric::kIaePaper, &PaperExperiment::iae},
};

// reports/paper.json: Tables 4-9, typed in by hand.
struct PaperTables {
  std::string source;
  std::vector<PaperExperiment> experiments;  // in name order

  const PaperExperiment* Find(std::string_view experiment) const;
};

// Reads and validates a paper.json: {"source": text, "experiments": {"<name>":
// {"table_settling": n, "table_errors": n, "settling_time"|"rmse"|"iae": {"pid"|"rcsmc"|
// "abftsmc": [3 numbers >= 0, null allowed for settling_time only]}}}}. InputError naming the
// file and the field for anything else (a missing key, a wrong type, an unknown key).
PaperTables ReadPaperTables(const std::filesystem::path& path);
PaperTables ParsePaperTables(const nlohmann::json& json, const std::string& file);

// The "experiments" object of paper.json, as it was read (for tables.json's "paper").
nlohmann::json PaperExperimentsJson(const PaperTables& paper);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_REPORT_PAPER_H_
