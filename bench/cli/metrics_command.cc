// `eodbench metrics --trace FILE.csv [--voltage-limit V]`: the metrics of bench/metrics/metrics.h
// for a trace, as JSON on stdout (layout in bench/metrics/metrics_json.h). main() checks that
// the JSON reached stdout: a full disk or a closed stdout is exit 2, not 0.

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/cli/commands.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/metrics/metrics_json.h"
#include "bench/metrics/trace_metrics.h"

namespace eodbench {

void AddMetricsCommand(CLI::App& app) {
  struct Options {
    std::string trace;
    TraceMetricsSettings settings;
  };
  // The callback runs after AddMetricsCommand returns, so the options must outlive it.
  auto options = std::make_shared<Options>();

  CLI::App* command = app.add_subcommand(
      "metrics", "Compute the tracking and control metrics of a trace CSV; JSON on stdout");
  // No CLI::ExistingFile check: a missing file must be an InputError (exit 2) naming it.
  command
      ->add_option("--trace", options->trace,
                   "Trace CSV with columns t,qd1,qd2,qd3,q1,q2,q3 (deg) and optionally "
                   "u1,u2,u3 (V) and sample")
      ->required();
  command
      ->add_option("--voltage-limit", options->settings.control.voltage_limit,
                   "Voltage at which a command counts as saturated (V)")
      ->capture_default_str();

  command->callback([options] {
    const double limit = options->settings.control.voltage_limit;
    if (!(limit > 0.0) || !std::isfinite(limit)) {
      throw InputError("command line", "--voltage-limit",
                       "expected a positive number of volts, got " + FormatExact(limit));
    }
    // Computed in full before anything is printed: bad input writes nothing.
    const std::string text =
        nlohmann::json(ReadTraceMetrics(options->trace, options->settings)).dump(2);
    std::cout << text << '\n' << std::flush;
  });
}

}  // namespace eodbench
