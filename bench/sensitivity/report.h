#ifndef EODBENCH_BENCH_SENSITIVITY_REPORT_H_
#define EODBENCH_BENCH_SENSITIVITY_REPORT_H_

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bench/sensitivity/study.h"

namespace eodbench {

// What the study says in plain words, computed from its numbers: per effect the largest move
// of a headline metric, runs that stop settling, changes of the best controller and reversed
// pairs, and how far apart the controllers are on each suite. One sentence each, in report
// order.
std::vector<std::string> StudyFindings(const Study& study);

// reports/sensitivity.json: {"generated_by", "design", "scenarios": [{"name", "kind"}],
// "controllers", "effects": [{"key", "pointer", "unit", "off", "low", "high", "meaning"}],
// "plants": [{"effect", "end", "value"}] (the baseline first, effect null),
// "results": [per plant {"scenarios": {"<name>": {"controllers": {"<c>": {"ok", "headline":
// {"<metric>": v}, "joints": [{"<metric>": v} x 3]}}, "rankings": {"<metric>": {"order",
// "best", "spread", "flips": [[better, worse]]}}}}}], "findings", "failures"}. A metric without
// a value (never settled, no steady window, diverged) and an infinite spread are null.
// Reproducible bit for bit: no wall clock in it.
nlohmann::json StudyJson(const Study& study);

// reports/sensitivity.md: the findings, a summary per effect, the baseline, and per effect
// every controller's headline metrics at both ends against the baseline.
std::string StudyMarkdown(const Study& study);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SENSITIVITY_REPORT_H_
