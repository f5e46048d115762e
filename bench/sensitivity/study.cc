#include "bench/sensitivity/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/runner/batch.h"
#include "bench/runner/controller_setup.h"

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

std::vector<Metric> HeadlineMetrics(SectionKind kind) {
  if (kind == SectionKind::kPaper) return {Metric::kRmse10s, Metric::kSettlingTime};
  return {Metric::kSteadyRmse, Metric::kLimitCycle};
}

double JointValue(const JointMetrics& joint, Metric metric) {
  return MetricValue(metric, joint).value_or(kNone);
}

double Headline(const RunScore& score, Metric metric) {
  if (!score.ok) return kNone;
  double sum = 0.0;
  for (const JointMetrics& joint : score.joints) sum += JointValue(joint, metric);
  return sum / static_cast<double>(score.joints.size());
}

double MetricFloor(Metric metric) {
  return metric == Metric::kSettlingTime ? kTimeFloorS : kAngleFloorDeg;
}

bool ClearlyBetter(double a, double b, double floor) {
  if (std::isinf(a)) return false;
  if (std::isinf(b)) return true;
  return a * (1.0 + kRankTolerance) < b && b - a > floor;
}

Ranking RankControllers(const Study& study, size_t plant, size_t scenario, Metric metric) {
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
  CheckParamsInRun(options.params, options.controllers, "the study's controllers",
                   "add it with --controllers");
  std::vector<ControllerRequest> requests;
  for (const std::string& name : options.controllers) {
    const auto file = options.params.find(name);
    study.params.push_back(file == options.params.end() ? ParamsSource{}
                                                        : ParamsSource{"--params", file->second});
    requests.push_back({.law = name, .params_file = study.params.back().file});
  }
  study.effects = options.effects;
  study.plants.push_back({});
  for (size_t e = 0; e < options.effects.size(); ++e) {
    const std::string key(EffectInfo(options.effects[e].effect).key);
    CheckLevel(options.effects[e].effect, options.effects[e].low, "", "level " + key + " (low)");
    CheckLevel(options.effects[e].effect, options.effects[e].high, "", "level " + key + " (high)");
    study.plants.push_back({static_cast<int>(e), false, options.effects[e].low});
    study.plants.push_back({static_cast<int>(e), true, options.effects[e].high});
  }

  // Every plant of every scenario is read and checked before anything runs; each MJCF and
  // backlash shape is compiled once (ModelCache).
  const size_t n_scenarios = options.scenarios.size();
  std::vector<PreparedScenario> prepared(study.plants.size() * n_scenarios);
  ModelCache models;
  for (size_t s = 0; s < n_scenarios; ++s) {
    const StudyScenario& source = options.scenarios[s];
    const std::string file = source.path.string();
    // The file as it is must be a valid scenario: an effect out of range is a mistake in it
    // even though the study strips it.
    const Scenario base = StripEffects(ReadScenario(source.path));
    if (std::find(study.scenarios.begin(), study.scenarios.end(), base.name) !=
        study.scenarios.end()) {
      throw InputError(
          file, "name",
          "expected a name no other scenario of the study has, got '" + base.name + "' twice");
    }
    study.scenarios.push_back(base.name);
    study.kinds.push_back(source.kind);
    for (size_t p = 0; p < study.plants.size(); ++p) {
      const StudyPlant& plant = study.plants[p];
      Scenario scenario = plant.effect < 0
                              ? base
                              : WithEffect(base, options.effects[plant.effect].effect, plant.value);
      prepared[p * n_scenarios + s] = PrepareScenario(std::move(scenario), &models);
    }
    for (const ControllerRequest& request : requests) MakeRunPlan(prepared[s], request);
  }

  const size_t count = prepared.size() * requests.size();
  study.runs.assign(count, {});
  std::vector<std::string> failure(count);
  std::vector<double> steps(count, 0.0);
  study.jobs = RunBatch(
      prepared, requests, options.jobs, TraceDetail::kMetrics, [&](size_t k, BatchRun& run) {
        const size_t ps = run.scenario;  // p * n_scenarios + s
        const RunResult& result = run.result;
        steps[k] = static_cast<double>(prepared[ps].scenario.PhysicsSteps());
        RunScore& score = study.runs[k];
        if (result.status != RunStatus::kOk) {
          failure[k] = study.scenarios[ps % n_scenarios] + "/" + run.plan.name + "/" +
                       PlantLabel(options.effects, study.plants[ps / n_scenarios]) +
                       ": at t = " + FormatExact(result.failure_time) +
                       " s: " + result.failure_reason;
          return;
        }
        score.ok = true;
        for (int j = 0; j < kJoints; ++j) score.joints[j] = std::move(run.metrics[j]);
      });
  for (size_t k = 0; k < count; ++k) {
    if (!failure[k].empty()) study.failures.push_back(failure[k]);
    study.physics_steps += steps[k];
  }
  study.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return study;
}

}  // namespace eodbench
