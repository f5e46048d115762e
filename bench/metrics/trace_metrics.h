#ifndef EODBENCH_BENCH_METRICS_TRACE_METRICS_H_
#define EODBENCH_BENCH_METRICS_TRACE_METRICS_H_

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/io/csv.h"
#include "bench/metrics/metrics.h"
#include "bench/metrics/tool_metrics.h"

namespace eodbench {

// The metrics of a recorded trace (`eodbench metrics`), defined in metrics.h.
//
// Columns are found by header name, in any order; columns not listed here are ignored.
//   t                 s, strictly increasing, at least 2 rows
//   qd1 qd2 qd3       deg, reference          (required)
//   q1 q2 q3          deg, true joint angle   (required)
//   u1 u2 u3          V, voltage applied from this row's t until the next row's (optional:
//                     all three or none; without them there are no control metrics)
//   sample            1 on the rows where the controller sampled and issued u, else 0
//                     (optional; the runner writes it)
//
// Control samples: the rows with sample = 1; the first data row must be one, because the
// voltage held before it is unknown. Without a `sample` column every row is taken as a
// control sample. That choice loses nothing for a zero-order-held u: effort is the same
// ZOH integral, the chattering sum is the same (repeated values add |Δu| = 0), and the
// saturation fraction becomes the share of rows, i.e. of time, spent saturated, which
// equals the share of samples when the control period is a whole number of rows. (Taking
// only the rows where u changes would undercount saturation, whose samples often repeat
// ±12 V.) The last control sample's voltage is held until the last row's t.
struct TraceMetricsSettings {
  SettlingSettings settling;
  ControlSettings control;
};

struct TraceMetrics {
  std::size_t rows = 0;                        // data rows
  double t_start = 0.0;                        // s, first row
  double t_end = 0.0;                          // s, last row
  double voltage_limit = 0.0;                  // V, used for the saturation fraction
  std::optional<std::size_t> control_samples;  // nullopt: no u columns
  bool control_samples_from_column = false;    // true: from `sample`; false: every row
  std::vector<JointMetrics> joints;            // joints 1..3, in order
  std::optional<ToolMetrics> tool;             // at the gripper (tool_metrics.h)
};

// @throws InputError naming `file`, the column and (for a bad value) the data row
//   (1-based, counting data rows only) if a required column is missing, only some of
//   u1..u3 are present, `sample` holds anything but 0 or 1 or does not start with 1, t is
//   not strictly increasing, or there are fewer than 2 rows.
TraceMetrics ComputeTraceMetrics(const CsvTable& table, const std::string& file,
                                 const TraceMetricsSettings& settings = {});

// Reads and parses `path` first; a missing or unreadable file is an InputError naming it.
TraceMetrics ReadTraceMetrics(const std::filesystem::path& path,
                              const TraceMetricsSettings& settings = {});

}  // namespace eodbench

#endif  // EODBENCH_BENCH_METRICS_TRACE_METRICS_H_
