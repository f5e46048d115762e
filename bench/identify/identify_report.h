#ifndef EODBENCH_BENCH_IDENTIFY_IDENTIFY_REPORT_H_
#define EODBENCH_BENCH_IDENTIFY_IDENTIFY_REPORT_H_

// reports/identification.json and reports/real-arm.md, from a fit and its predictions.
// Nothing in them depends on the thread count or the clock.

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "bench/identify/identify.h"
#include "bench/identify/prediction.h"

namespace eodbench {

// How the identification was run, echoed into both reports.
struct IdentifyProcedure {
  std::string scenario;  // the fitted scenario file, as given
  std::string paper;     // paper.json, as given
  FitBounds bounds;
  FitOptions options;  // starts, budget, seed, profile_points
  int tune_budget = 150;
  std::uint64_t tune_seed = 1;
};

// |log ratio| over the out-of-sample cells of one paper table.
struct TableSummary {
  int table = 0;
  std::string experiment;
  int cells = 0;              // cells with a log ratio
  int settling_mismatch = 0;  // one side settled, the other did not
  double median_abs = 0.0;
  double worst_abs = 0.0;
  std::string worst_cell;  // e.g. "pid q3 rmse_10s"
};
std::vector<TableSummary> SummarizeTables(const std::vector<CellComparison>& cells,
                                          const PaperTables& paper);

nlohmann::json IdentificationJson(const IdentifyProcedure& procedure, const FitResult& fit,
                                  const std::optional<Prediction>& prediction,
                                  const PaperTables& paper);

std::string RealArmMarkdown(const IdentifyProcedure& procedure, const FitResult& fit,
                            const std::optional<Prediction>& prediction, const PaperTables& paper);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IDENTIFY_IDENTIFY_REPORT_H_
