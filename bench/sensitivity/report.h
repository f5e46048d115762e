#ifndef EODBENCH_BENCH_SENSITIVITY_REPORT_H_
#define EODBENCH_BENCH_SENSITIVITY_REPORT_H_

#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bench/sensitivity/study.h"

namespace eodbench {

// What the study says ("What it says" in sensitivity.md, "findings" in sensitivity.json), as
// typed values computed from its numbers, in report order: per effect the largest move of a
// headline metric, runs that stop settling, changes of the best controller and reversed pairs;
// the effects that move nothing; how far apart the controllers are on each suite; the runs
// that diverged. FindingText renders one as the sentence both files print.

// The largest relative move of a finite headline metric under one effect (either end), on
// values raised to the metric's floor.
struct HeadlineMove {
  double relative = 0.0;
  size_t plant = 0;
  size_t scenario = 0;
  size_t controller = 0;
  Metric metric = Metric::kRmse10s;
  double baseline = 0.0;  // the headline on the baseline
  double value = 0.0;     // and with the effect
  int joint = 0;          // 0-based: the joint whose value moved most
  double joint_baseline = 0.0;
  double joint_value = 0.0;
};

// A run whose headline metric has a value on one of the two plants only: a joint that no longer
// settles under the effect, or one that now does (`gains`).
struct ValueChange {
  size_t plant = 0;
  size_t scenario = 0;
  size_t controller = 0;
  Metric metric = Metric::kRmse10s;
  bool gains = false;
};

// A (scenario, metric) cell where none of the baseline's best is among the best any more.
struct BestChange {
  size_t plant = 0;
  size_t scenario = 0;
  Metric metric = Metric::kRmse10s;
  std::vector<size_t> best;           // controllers
  std::vector<size_t> baseline_best;  // controllers
};

// Plants against the baseline, over every (scenario, metric) cell.
struct PlantChanges {
  std::vector<ValueChange> values;
  std::vector<BestChange> best;
  size_t flips = 0;  // reversed pairs
  size_t cells = 0;  // cells compared
};

// An effect that moves a headline metric by 0.1 % or more, or changes whether a run has one.
struct EffectFinding {
  size_t effect = 0;                 // index into Study::effects
  std::optional<HeadlineMove> move;  // none: no finite headline moved by 0.1 % or more
  PlantChanges changes{};            // both ends, the low end's first
};

// The effects that move no headline metric of any controller by 0.1 % or more.
struct UnmovedFinding {
  std::vector<size_t> effects;  // indices into Study::effects
};

// How far apart the controllers are on one suite and metric.
struct SpreadFinding {
  struct Widening {
    size_t plant = 0;
    size_t scenario = 0;
    double baseline = 0.0;  // the cell's spread on the baseline
    double spread = 0.0;    // and on this plant
  };
  SectionKind kind = SectionKind::kPaper;
  Metric metric = Metric::kRmse10s;
  double baseline_spread = 0.0;               // the largest finite one on the baseline (0: none)
  std::optional<size_t> baseline_scenario{};  // where it is
  std::optional<Widening> widest{};           // the largest growth of a cell's finite spread
  double largest_spread = 0.0;                // on any plant, the baseline included
};

// Runs that diverged (Study::failures).
struct DivergedFinding {
  size_t runs = 0;
};

using Finding = std::variant<EffectFinding, UnmovedFinding, SpreadFinding, DivergedFinding>;

std::vector<Finding> StudyFindings(const Study& study);
std::string FindingText(const Study& study, const Finding& finding);

// reports/sensitivity.json: {"generated_by", "design", "scenarios": [{"name", "kind"}],
// "controllers", "params": {"<c>": {"set": "scenario" or "--params", "file" (with --params)}},
// "effects": [{"key", "pointer", "unit", "off", "low", "high", "meaning"}],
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
