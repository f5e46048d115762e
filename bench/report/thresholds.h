#ifndef EODBENCH_BENCH_REPORT_THRESHOLDS_H_
#define EODBENCH_BENCH_REPORT_THRESHOLDS_H_

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "bench/metrics/metric_table.h"

namespace eodbench {

// The regression rule (reports/README.md): for every experiment, controller, joint and
// gated metric (MetricInfo::gated: rmse, iae, settling_time, steady_rmse, limit_cycle),
// bound = measured x (1 + relative) + floor, with floors of 0.01 deg (RMSE, steady RMSE,
// limit cycle), 0.05 deg s (IAE) and 0.05 s (settling time). A metric that was null (a
// settling time that never settled, a steady RMSE without a steady window) gets no bound.
struct ThresholdRule {
  double relative = 0.05;
  double floor_rmse = 0.01;      // deg
  double floor_iae = 0.05;       // deg s
  double floor_settling = 0.05;  // s
  double floor_steady = 0.01;    // deg, steady RMSE and limit cycle

  // The floor of a gated metric's bound. @throws std::logic_error for any other metric.
  double Floor(Metric metric) const;
};

// Bounds for every run of a tables.json (`tables_file` names it in messages). Nothing in the
// document is taken on trust: a missing or mistyped field is an InputError naming the file
// and the dotted field; so is a rule whose margin is not a number in [0, 10] (NaN included).
nlohmann::json MakeThresholds(const nlohmann::json& tables, const ThresholdRule& rule,
                              const std::string& tables_file = "--results");

// One line per violated bound ("exp1 pid q2 rmse 1.234 > 1.100"), per diverged run, and per
// run that has bounds but no result ("exp1 pid: no result ..."); empty when everything is
// within bounds. `file` names the thresholds and `tables_file`
// the tables in messages; either malformed is an InputError naming the file and the field.
std::vector<std::string> CheckThresholds(const nlohmann::json& thresholds,
                                         const nlohmann::json& tables, const std::string& file,
                                         const std::string& tables_file = "--results");

// The runs of the tables that the thresholds do not gate, "<experiment> <controller>" in the
// order of the tables file: a controller (a plugin's, say) or an experiment that has results but no
// bounds. Diverged runs count too: they would get no bound from MakeThresholds either, but
// their controller still has none. Same errors as CheckThresholds for malformed documents.
std::vector<std::string> UngatedRuns(const nlohmann::json& thresholds, const nlohmann::json& tables,
                                     const std::string& file,
                                     const std::string& tables_file = "--results");

// `made` (MakeThresholds) restricted to `controllers`; each must have a bound somewhere in it,
// else an InputError naming `flag`.
nlohmann::json SelectControllers(const nlohmann::json& made,
                                 const std::vector<std::string>& controllers,
                                 const std::string& flag);

// `existing` (a thresholds file, `file` in messages) with the bounds of every controller of
// `selected` (SelectControllers) replaced by those of `selected`, in every experiment; the other
// controllers' bounds stay exactly as they were. InputError if `existing` is malformed or its
// "rule" is not `selected`'s (the two would be derived with different margins).
nlohmann::json MergeThresholds(const nlohmann::json& existing, const nlohmann::json& selected,
                               const std::vector<std::string>& controllers,
                               const std::string& file);
}  // namespace eodbench

#endif  // EODBENCH_BENCH_REPORT_THRESHOLDS_H_
