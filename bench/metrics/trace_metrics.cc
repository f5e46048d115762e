#include "bench/metrics/trace_metrics.h"

#include <stdexcept>
#include <string_view>

#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "controllers/common/types.h"

namespace eodbench {
namespace {

std::string ColumnName(std::string_view stem, int joint) {
  return std::string(stem) + std::to_string(joint);
}

std::string RowField(std::string_view column, std::size_t row) {
  return "column '" + std::string(column) + "', data row " + std::to_string(row + 1);
}

// Checked here rather than left to ComputeTrackingMetrics so that the message names the
// column and row of the file instead of an index into a span.
void RequireIncreasingTime(const std::vector<double>& t, const std::string& file) {
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      throw InputError(file, RowField("t", i),
                       "expected a time after the previous row's " + FormatExact(t[i - 1]) +
                           " s, got " + FormatExact(t[i]));
    }
  }
}

// Which rows are control samples: the rows flagged in `sample`, or every row without it.
std::vector<std::size_t> ControlSampleRows(const CsvTable& table, const std::string& file) {
  std::vector<std::size_t> rows;
  if (!table.Has("sample")) {
    rows.resize(table.rows());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
    return rows;
  }
  const std::vector<double>& flag = table.Column("sample");
  for (std::size_t i = 0; i < flag.size(); ++i) {
    if (flag[i] != 0.0 && flag[i] != 1.0) {
      throw InputError(file, RowField("sample", i), "expected 0 or 1, got " + FormatExact(flag[i]));
    }
    if (flag[i] == 1.0) rows.push_back(i);
  }
  if (flag.front() != 1.0) {
    throw InputError(file, RowField("sample", 0),
                     "expected 1: the first row must be a control sample, since the voltage "
                     "held before it is unknown");
  }
  return rows;
}

}  // namespace

TraceMetrics ComputeTraceMetrics(const CsvTable& table, const std::string& file,
                                 const TraceMetricsSettings& settings) {
  const std::vector<double>& t = table.Column("t");
  std::vector<const std::vector<double>*> qd, q;
  for (int j = 1; j <= kJoints; ++j) qd.push_back(&table.Column(ColumnName("qd", j)));
  for (int j = 1; j <= kJoints; ++j) q.push_back(&table.Column(ColumnName("q", j)));

  int u_columns = 0;
  for (int j = 1; j <= kJoints; ++j) u_columns += table.Has(ColumnName("u", j)) ? 1 : 0;
  if (u_columns != 0 && u_columns != kJoints) {
    for (int j = 1; j <= kJoints; ++j) {
      if (!table.Has(ColumnName("u", j))) {
        throw InputError(file, "column '" + ColumnName("u", j) + "'",
                         "expected u1, u2 and u3 all present or all absent, but it is missing "
                         "while another u column is present");
      }
    }
  }
  const bool has_control = u_columns == kJoints;

  if (table.rows() < 2) {
    throw InputError(file, "",
                     "expected at least 2 data rows, got " + std::to_string(table.rows()));
  }
  RequireIncreasingTime(t, file);

  TraceMetrics metrics;
  metrics.rows = table.rows();
  metrics.t_start = t.front();
  metrics.t_end = t.back();
  metrics.voltage_limit = settings.control.voltage_limit;

  std::vector<std::size_t> sample_rows;
  std::vector<double> sample_t;
  if (has_control) {
    sample_rows = ControlSampleRows(table, file);
    metrics.control_samples = sample_rows.size();
    metrics.control_samples_from_column = table.Has("sample");
    for (const std::size_t row : sample_rows) sample_t.push_back(t[row]);
  }

  // The spans were checked above; what can still fail is a setting or an overflow, which
  // the messages of metrics.cc describe well enough once the file is named.
  Translate<std::invalid_argument>({file, "", ""}, [&] {
    for (int j = 1; j <= kJoints; ++j) {
      JointMetrics joint;
      joint.tracking = ComputeTrackingMetrics(j, t, *qd[j - 1], *q[j - 1], settings.settling);
      if (has_control) {
        const std::vector<double>& u_column = table.Column(ColumnName("u", j));
        std::vector<double> u;
        u.reserve(sample_rows.size());
        for (const std::size_t row : sample_rows) u.push_back(u_column[row]);
        joint.control = ComputeControlMetrics(sample_t, u, t.back(), settings.control);
      }
      metrics.joints.push_back(std::move(joint));
    }
    metrics.tool = ComputeToolMetrics({t, {*qd[0], *qd[1], *qd[2]}, {*q[0], *q[1], *q[2]}},
                                      metrics.joints, settings.settling);
  });
  return metrics;
}

TraceMetrics ReadTraceMetrics(const std::filesystem::path& path,
                              const TraceMetricsSettings& settings) {
  return ComputeTraceMetrics(CsvTable::Read(path), path.string(), settings);
}

}  // namespace eodbench
