#include "bench/sensitivity/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"

namespace eodbench {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

std::string PlantLabel(const std::vector<EffectLevels>& effects, const StudyPlant& plant) {
  if (plant.effect < 0) return "baseline";
  return std::string(EffectInfo(effects[plant.effect].effect).key) + "=" + FormatExact(plant.value);
}

}  // namespace

EffectLevels PriorLevels(Effect effect) {
  const EffectRange& prior = EffectInfo(effect).prior;
  return {effect, prior.min, prior.max};
}

std::string_view HeadlineMetricKey(HeadlineMetric metric) {
  switch (metric) {
    case HeadlineMetric::kRmse10s: return "rmse_10s";
    case HeadlineMetric::kSettlingTime: return "settling_time";
    case HeadlineMetric::kSteadyRmse: return "steady_rmse";
    case HeadlineMetric::kLimitCycle: return "limit_cycle";
  }
  return "";
}

std::string_view HeadlineMetricUnit(HeadlineMetric metric) {
  return metric == HeadlineMetric::kSettlingTime ? "s" : "deg";
}

std::vector<HeadlineMetric> HeadlineMetrics(SectionKind kind) {
  if (kind == SectionKind::kPaper) return {HeadlineMetric::kRmse10s, HeadlineMetric::kSettlingTime};
  return {HeadlineMetric::kSteadyRmse, HeadlineMetric::kLimitCycle};
}

double JointValue(const JointScore& joint, HeadlineMetric metric) {
  switch (metric) {
    case HeadlineMetric::kRmse10s: return joint.rmse_10s;
    case HeadlineMetric::kSettlingTime: return joint.settling_time.value_or(kNone);
    case HeadlineMetric::kSteadyRmse: return joint.steady_rmse.value_or(kNone);
    case HeadlineMetric::kLimitCycle: return joint.limit_cycle;
  }
  return kNone;
}

double Headline(const RunScore& score, HeadlineMetric metric) {
  if (!score.ok) return kNone;
  double sum = 0.0;
  for (const JointScore& joint : score.joints) sum += JointValue(joint, metric);
  return sum / static_cast<double>(score.joints.size());
}

double MetricFloor(HeadlineMetric metric) {
  return metric == HeadlineMetric::kSettlingTime ? kTimeFloorS : kAngleFloorDeg;
}

bool ClearlyBetter(double a, double b, double floor) {
  if (std::isinf(a)) return false;
  if (std::isinf(b)) return true;
  return a * (1.0 + kRankTolerance) < b && b - a > floor;
}

Ranking RankControllers(const Study& study, size_t plant, size_t scenario, HeadlineMetric metric) {
  Ranking r;
  r.floor = MetricFloor(metric);
  for (size_t c = 0; c < study.controllers.size(); ++c) {
    r.values.push_back(Headline(study.Run(plant, scenario, c), metric));
  }
  r.order.resize(r.values.size());
  std::iota(r.order.begin(), r.order.end(), size_t{0});
  std::stable_sort(r.order.begin(), r.order.end(),
                   [&](size_t a, size_t b) { return r.values[a] < r.values[b]; });
  for (size_t c : r.order) {
    if (!ClearlyBetter(r.values[r.order.front()], r.values[c], r.floor)) r.best.push_back(c);
  }
  const auto [lo, hi] = std::minmax_element(r.values.begin(), r.values.end());
  r.spread = std::isfinite(*hi) ? std::max(*hi, r.floor) / std::max(*lo, r.floor) : kNone;
  return r;
}

std::vector<Flip> Flips(const Ranking& baseline, const Ranking& effect) {
  std::vector<Flip> flips;
  for (size_t a = 0; a < effect.values.size(); ++a) {
    for (size_t b = 0; b < effect.values.size(); ++b) {
      if (ClearlyBetter(effect.values[a], effect.values[b], effect.floor) &&
          ClearlyBetter(baseline.values[b], baseline.values[a], baseline.floor)) {
        flips.push_back({a, b});
      }
    }
  }
  return flips;
}

Study RunStudy(const StudyOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Study study;
  study.controllers = options.controllers;
  study.effects = options.effects;
  study.plants.push_back({});
  for (size_t e = 0; e < options.effects.size(); ++e) {
    const std::string key(EffectInfo(options.effects[e].effect).key);
    CheckLevel(options.effects[e].effect, options.effects[e].low, "", "level " + key + " (low)");
    CheckLevel(options.effects[e].effect, options.effects[e].high, "", "level " + key + " (high)");
    study.plants.push_back({static_cast<int>(e), false, options.effects[e].low});
    study.plants.push_back({static_cast<int>(e), true, options.effects[e].high});
  }

  // Every plant of every scenario is read and checked before anything runs; each MJCF, and
  // each backlash shape, is compiled once.
  const size_t n_scenarios = options.scenarios.size();
  std::vector<PreparedScenario> prepared(study.plants.size() * n_scenarios);
  ModelCache models;
  for (size_t s = 0; s < n_scenarios; ++s) {
    const StudyScenario& source = options.scenarios[s];
    const std::string file = source.path.string();
    // The file as it is must be a valid scenario: an effect out of range is a mistake in it
    // even though the study strips it.
    const Scenario base = StripEffects(ReadScenario(source.path));
    if (std::find(study.scenarios.begin(), study.scenarios.end(), base.name) != study.scenarios.end()) {
      throw InputError(file, "name", "expected a name no other scenario of the study has, got '" +
                                         base.name + "' twice");
    }
    study.scenarios.push_back(base.name);
    study.kinds.push_back(source.kind);
    for (size_t p = 0; p < study.plants.size(); ++p) {
      const StudyPlant& plant = study.plants[p];
      Scenario scenario =
          plant.effect < 0 ? base : WithEffect(base, options.effects[plant.effect].effect, plant.value);
      prepared[p * n_scenarios + s] = PrepareScenario(std::move(scenario), models);
    }
    for (const std::string& name : options.controllers) {
      BuildController(name, prepared[s].scenario, prepared[s].Context(), {}, {});
    }
  }

  const size_t n_controllers = options.controllers.size();
  const size_t count = prepared.size() * n_controllers;
  study.runs.assign(count, {});
  std::vector<std::string> failure(count);
  std::vector<double> steps(count, 0.0);
  study.jobs = JobThreads(options.jobs, count);
  RunJobs(count, study.jobs, [&](size_t k) {
    const size_t c = k % n_controllers;
    const size_t ps = k / n_controllers;  // p * n_scenarios + s
    const PreparedScenario& run = prepared[ps];
    BuiltController built = BuildController(options.controllers[c], run.scenario, run.Context(), {}, {});
    std::vector<JointMetrics> metrics;
    const RunResult result = SimulateAndScore(run, *built.controller, &metrics, TraceDetail::kMetrics);
    steps[k] = static_cast<double>(run.scenario.PhysicsSteps());
    RunScore& score = study.runs[k];
    if (result.status != RunStatus::kOk) {
      failure[k] = study.scenarios[ps % n_scenarios] + "/" + options.controllers[c] + "/" +
                   PlantLabel(options.effects, study.plants[ps / n_scenarios]) + ": at t = " +
                   FormatExact(result.failure_time) + " s: " + result.failure_reason;
      return;
    }
    score.ok = true;
    for (int j = 0; j < kJoints; ++j) score.joints[j] = JointScoreOf(metrics[j]);
  });
  for (size_t k = 0; k < count; ++k) {
    if (!failure[k].empty()) study.failures.push_back(failure[k]);
    study.physics_steps += steps[k];
  }
  study.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return study;
}

}  // namespace eodbench
