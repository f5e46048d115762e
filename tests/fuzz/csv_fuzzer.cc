// libFuzzer target: the CSV readers. Bytes -> CsvTable::Parse -> ComputeTraceMetrics (what
// `eodbench metrics` does with a trace), and the same bytes as a voltage schedule through
// ParseVoltageCsv (what `--voltages` does after reading the file) -> ReplayController.
//
// Expected outcomes: an InputError. A crash, a sanitizer report, any other exception, or an
// accepted input that breaks a promise of trace_metrics.h / scenario.h (checked below: every
// metric finite, fractions in [0, 1], a schedule the replay controller accepts) is a finding.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bench/io/csv.h"
#include "bench/io/input_error.h"
#include "bench/metrics/trace_metrics.h"
#include "bench/scenario/scenario.h"
#include "controllers/replay/replay.h"
#include "tests/fuzz/fuzz_support.h"

namespace eodbench {
namespace {

using fuzz::Finding;

void RequireFinite(double x, const std::string& what) {
  if (!std::isfinite(x)) Finding(what + " is not finite");
}

void RequireFinite(const std::optional<double>& x, const std::string& what) {
  if (x) RequireFinite(*x, what);
}

void CheckMetrics(const TraceMetrics& m, const CsvTable& table) {
  if (m.rows != table.rows() || m.rows < 2) Finding("row count");
  if (!(m.t_end > m.t_start)) Finding("t_end <= t_start");
  if (m.joints.size() != static_cast<size_t>(kJoints)) Finding("joint count");
  for (const JointMetrics& j : m.joints) {
    const std::string q = "q" + std::to_string(j.tracking.joint);
    RequireFinite(j.tracking.rmse, q + " rmse");
    RequireFinite(j.tracking.iae, q + " iae");
    RequireFinite(j.tracking.settling_time, q + " settling_time");
    RequireFinite(j.tracking.max_error_after_settling, q + " max_error_after_settling");
    for (const SegmentMetrics& s : j.tracking.segments) {
      RequireFinite(s.e0, q + " segment e0");
      RequireFinite(s.settling_time, q + " segment settling_time");
      RequireFinite(s.max_error_after_band, q + " segment max_error_after_band");
    }
    if (j.control.has_value() != m.control_samples.has_value()) Finding(q + " control presence");
    if (j.control) {
      RequireFinite(j.control->effort, q + " effort");
      RequireFinite(j.control->chattering, q + " chattering");
      const double f = j.control->saturation_fraction;
      if (!(f >= 0.0 && f <= 1.0)) Finding(q + " saturation_fraction outside [0, 1]");
    }
  }
}

void CheckTrace(std::string_view text) {
  try {
    const CsvTable table = CsvTable::Parse(text, "fuzz-trace.csv");
    CheckMetrics(ComputeTraceMetrics(table, "fuzz-trace.csv"), table);
  } catch (const InputError&) {
    // expected: a refused trace
  }
}

void CheckSchedule(std::string_view text) {
  try {
    std::vector<VoltageRow> rows = ParseVoltageCsv(text, "fuzz.csv");
    if (rows.empty()) Finding("accepted an empty schedule");
    try {
      ReplayController replay(std::move(rows));
    } catch (const std::invalid_argument& e) {
      Finding(std::string("ParseVoltageCsv accepted a schedule ReplayController refuses: ") +
              e.what());
    }
  } catch (const InputError&) {
    // expected: a refused schedule
  }
}

}  // namespace
}  // namespace eodbench

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text = eodbench::fuzz::Text(data, size);
  try {
    eodbench::CheckTrace(text);
    eodbench::CheckSchedule(text);
  } catch (const std::exception& e) {
    eodbench::fuzz::UnexpectedException(e);
  }
  return 0;
}
