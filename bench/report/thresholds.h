#ifndef EODBENCH_BENCH_REPORT_THRESHOLDS_H_
#define EODBENCH_BENCH_REPORT_THRESHOLDS_H_

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace eodbench {

// The regression rule (reports/README.md): for every experiment, controller, joint and
// gated metric, bound = measured x (1 + relative) + floor, with floors of 0.01 deg (RMSE,
// steady RMSE, limit cycle), 0.05 deg s (IAE) and 0.05 s (settling time). A metric that was
// null (a settling time that never settled, a steady RMSE without a steady window) gets no
// bound.
struct ThresholdRule {
  double relative = 0.05;
  double floor_rmse = 0.01;      // deg
  double floor_iae = 0.05;       // deg s
  double floor_settling = 0.05;  // s
  double floor_steady = 0.01;    // deg, steady RMSE and limit cycle
};

// Bounds for every run of a tables.json (`tables_file` names it in messages). Nothing in the
// document is taken on trust: a missing or mistyped field is an InputError naming the file
// and the dotted field; so is a rule whose margin is not a number in [0, 10] (NaN included).
nlohmann::json MakeThresholds(const nlohmann::json& tables, const ThresholdRule& rule,
                              const std::string& tables_file = "--results");

// One line per violated bound ("exp1 pid q2 rmse 1.234 > 1.100"), or a missing or diverged
// run; empty when everything is within bounds. `file` names the thresholds and `tables_file`
// the tables in messages; either malformed is an InputError naming the file and the field.
std::vector<std::string> CheckThresholds(const nlohmann::json& thresholds,
                                         const nlohmann::json& tables, const std::string& file,
                                         const std::string& tables_file = "--results");

}  // namespace eodbench

#endif  // EODBENCH_BENCH_REPORT_THRESHOLDS_H_
