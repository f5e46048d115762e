#include "bench/tuning/tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/runner/run_report.h"
#include "bench/tuning/nelder_mead.h"

namespace eodbench {

double TuningObjective(const RunResult& result, const std::vector<JointMetrics>& metrics,
                       double chattering_weight) {
  if (result.status != RunStatus::kOk || metrics.empty()) return kDivergedObjective;
  double j = 0.0;
  for (const JointMetrics& m : metrics) {
    j += m.tracking.iae + chattering_weight * (m.control ? m.control->chattering : 0.0);
  }
  return std::isfinite(j) ? j : kDivergedObjective;
}

std::vector<std::string> TuningWarnings(const TuningResult& result, const TuningBox& box) {
  std::vector<std::string> warnings;
  for (const TunedParameter& t : box) {
    const double x = FindParameter(result.parameters, t.name)->value[0];
    // The distance to each bound as a fraction of the box's width, on the box's own scale.
    const auto scaled = [&](double v) { return t.log ? std::log(v) : v; };
    const double width = scaled(t.upper) - scaled(t.lower);
    // (lower < upper: ValidateTuningBox)
    const std::string box_text =
        "its box [" + FormatSignificant(t.lower, 6) + ", " + FormatSignificant(t.upper, 6) + "]";
    const std::string widen = ": the best value may lie outside (widen it with --bound " + t.name +
                              "=LOWER:UPPER or --box)";
    for (const auto& [bound, which] : {std::pair{t.lower, "lower"}, std::pair{t.upper, "upper"}}) {
      const double fraction = std::abs(scaled(x) - scaled(bound)) / width;
      if (fraction <= 1e-6) {
        warnings.push_back(t.name + " = " + FormatSignificant(x, 6) + " is on the " + which +
                           " bound of " + box_text + widen);
      } else if (fraction <= kNearBoundFraction) {
        warnings.push_back(t.name + " = " + FormatSignificant(x, 6) + " is near the " + which +
                           " bound of " + box_text + ", " + FormatSignificant(100.0 * fraction, 2) +
                           " % of its range " + (t.log ? "(in log scale) " : "") +
                           "from it (warned within " +
                           FormatSignificant(100.0 * kNearBoundFraction, 3) + " %)" + widen);
      }
    }
  }
  if (result.best_objective > result.default_objective) {
    warnings.push_back(
        "the tuned J = " + FormatSignificant(result.best_objective, 6) +
        " is worse than the defaults' J = " + FormatSignificant(result.default_objective, 6) +
        ": keep the defaults, or search from them (--start)");
  }
  return warnings;
}

TuningResult Tune(const PreparedScenario& prepared, const RunPlan& start_plan,
                  const TuningOptions& options) {
  const LawEntry& entry = *start_plan.entry;
  const TuningBox& box = options.box ? *options.box : entry.tuning;
  if (box.empty()) {
    throw InputError("--controller", entry.law.name, "has no tuning box: nothing to tune");
  }
  const ParameterList& defaults = start_plan.parameters;
  for (const TunedParameter& t : box) {
    if (FindParameter(defaults, t.name) == nullptr) {
      throw InputError("--controller", entry.law.name,
                       "its tuning box names '" + t.name + "', which is not one of its parameters");
    }
  }
  const ControllerContext context = prepared.Context();

  auto with = [&](std::span<const double> x) {
    ParameterList p = defaults;
    for (size_t k = 0; k < box.size(); ++k) FindParameter(p, box[k].name)->value = {x[k]};
    return p;
  };
  struct Scored {
    double objective;
    std::vector<JointMetrics> metrics;
  };
  auto score = [&](const ParameterList& p) -> Scored {
    // The search varies the plan's parameters: a combination the law refuses scores as a
    // diverged run rather than ending the search.
    std::unique_ptr<Controller> controller;
    try {
      controller = entry.law.make(p, context);
    } catch (const std::invalid_argument&) {
      return {kDivergedObjective, {}};
    }
    std::vector<JointMetrics> metrics;
    const RunResult result =
        SimulateAndScore(prepared, *controller, &metrics, TraceDetail::kMetrics);
    return {TuningObjective(result, metrics, options.chattering_weight), std::move(metrics)};
  };

  std::vector<double> start;
  std::vector<SearchDimension> dimensions;
  for (const TunedParameter& t : box) {
    start.push_back(t.start);  // within the box: ValidateTuningBox
    dimensions.push_back({t.lower, t.upper, t.log ? SearchScale::kLog : SearchScale::kLinear});
  }
  TuningResult result;
  result.default_objective = score(defaults).objective;
  const double start_objective = score(with(start)).objective;
  result.start_objective = start_objective;
  NelderMeadOptions nm;
  nm.budget = options.budget;
  nm.seed = options.seed;
  if (options.progress) {
    const auto began = std::chrono::steady_clock::now();
    double best = start_objective;
    nm.on_evaluation = [&options, began, best](int index, std::span<const double>,
                                               double value) mutable {
      best = std::min(best, value);
      options.progress(
          {.evaluation = index + 1,
           .budget = options.budget,
           .objective = value,
           .best = best,
           .seconds =
               std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count()});
    };
  }
  const NelderMeadResult best = MinimizeNelderMead(
      [&](std::span<const double> x) { return score(with(x)).objective; }, start, dimensions, nm);
  result.evaluations = best.evaluations;
  result.restarts = best.restarts;
  // Never report something worse than where the search started.
  if (best.value <= start_objective) {
    result.parameters = with(best.x);
    result.best_objective = best.value;
  } else {
    result.parameters = with(start);
    result.best_objective = start_objective;
  }
  const Scored final_score = score(result.parameters);
  for (const JointMetrics& m : final_score.metrics) {
    result.best_iae.push_back(m.tracking.iae);
    result.best_chattering.push_back(m.control ? m.control->chattering : 0.0);
  }
  return result;
}

}  // namespace eodbench
