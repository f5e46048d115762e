#include "bench/identify/identify.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "bench/io/counter_random.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/report/paper.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"
#include "bench/runner/model_cache.h"
#include "bench/scenario/scenario.h"
#include "bench/tuning/nelder_mead.h"

namespace eodbench {
namespace {

double Round(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

// Reads the scenario once; every evaluation writes its point into a copy (SetPoint) and takes
// the compiled models, the backlash one included, from the worker thread's cache.
class Evaluator {
 public:
  Evaluator(const std::filesystem::path& scenario_file, const FitNumbers& target)
      : target_(target), base_(ReadScenario(scenario_file)) {
    base_.controllers = nlohmann::json::object();  // ABFTSMC with Table 3's gains, nothing else
  }

  FitEvaluation operator()(const FitPoint& point) const {
    FitEvaluation e;
    Scenario scenario = base_;
    SetPoint(point, scenario.plant, scenario.sensors);
    const PreparedScenario prepared = PrepareScenario(std::move(scenario), &WorkerModels());
    const RunPlan built = MakeRunPlan(prepared, {.law = "abftsmc"});
    std::vector<JointMetrics> metrics;
    RunResult result;
    try {
      result = SimulateAndScore(prepared, *built.controller, &metrics, TraceDetail::kMetrics);
    } catch (const MujocoError&) {
      return e;
    }
    if (result.status != RunStatus::kOk || metrics.size() != kJoints) return e;
    e.ok = true;
    e.objective = 0.0;
    for (int j = 0; j < kJoints; ++j) {
      const JointTrackingMetrics& m = metrics[j].tracking;
      e.settled[j] = m.settling_time.has_value();
      e.ours[j] = m.settling_time.value_or(prepared.scenario.duration);
      e.ours[3 + j] = m.rmse_10s;
    }
    for (size_t k = 0; k < e.ours.size(); ++k) {
      e.log_ratio[k] = std::log(std::max(e.ours[k], 1e-9) / target_[k]);
      e.objective += e.log_ratio[k] * e.log_ratio[k];
    }
    if (!std::isfinite(e.objective)) e = FitEvaluation{};
    return e;
  }

 private:
  FitNumbers target_;
  Scenario base_;  // its `source` stays the file as read: no evaluation writes a run report
};

void Say(const FitOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

// Latin hypercube in the unit cube: point i of n has, in dimension k, the stratum perm_k(i)
// and a uniform position inside it; both from the counter-based generator, so a pure
// function of (seed, latency, i, k).
std::vector<std::array<double, kFitDimensions>> LatinHypercube(int n, std::uint64_t seed,
                                                               int latency) {
  std::vector<std::array<double, kFitDimensions>> points(n);
  for (int k = 0; k < kFitDimensions; ++k) {
    const std::string field =
        "identify/d" + std::to_string(latency) + "/" + std::string(EffectInfo(kFitEffects[k]).key);
    std::vector<double> keys(n);
    std::vector<double> offsets(n);
    for (int i = 0; i < n; ++i) {
      const UniformPair u = CounterUniforms(seed, static_cast<std::uint64_t>(i), field);
      keys[i] = u.u1;
      offsets[i] = u.u2;
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
    for (int stratum = 0; stratum < n; ++stratum) {
      points[order[stratum]][k] = (stratum + offsets[order[stratum]]) / n;
    }
  }
  return points;
}

double FromUnit(const FitBound& b, double u) { return b.lower + u * (b.upper - b.lower); }

}  // namespace

std::array<FitBound, kFitDimensions> PriorFitBounds() {
  std::array<FitBound, kFitDimensions> bounds;
  for (int k = 0; k < kFitDimensions; ++k) {
    const EffectRange& prior = EffectInfo(kFitEffects[k]).prior;
    bounds[k] = {prior.min, prior.max};
  }
  return bounds;
}

std::vector<int> PriorLatencyGrid() {
  const EffectRange& prior = EffectInfo(kFitLatency).prior;
  std::vector<int> grid;
  for (int d = static_cast<int>(prior.min); d <= static_cast<int>(prior.max); ++d)
    grid.push_back(d);
  return grid;
}

FitBounds ParseFitBounds(const nlohmann::json& json, const std::string& file) {
  FitBounds bounds;
  if (!json.is_object()) throw InputError(file, "", "expected a JSON object of bounds");
  const EffectEntry& latency = EffectInfo(kFitLatency);
  for (const auto& item : json.items()) {
    // Not a structured binding: clang (the fuzz build) does not capture one in a lambda.
    const std::string& key = item.key();
    const nlohmann::json& value = item.value();
    const auto it = std::find_if(kFitEffects.begin(), kFitEffects.end(),
                                 [&](Effect e) { return EffectInfo(e).key == key; });
    if (it != kFitEffects.end()) {
      const size_t k = static_cast<size_t>(it - kFitEffects.begin());
      const EffectEntry& effect = EffectInfo(*it);
      const std::string range =
          FormatRange(effect.legal.min, effect.legal.max, std::string(effect.unit));
      if (!value.is_array() || value.size() != 2 || !value[0].is_number() ||
          !value[1].is_number()) {
        throw InputError(file, key,
                         "expected [lower, upper] within " + range + ", got " + Describe(value));
      }
      const double lo = value[0].get<double>();
      const double hi = value[1].get<double>();
      if (!(lo >= effect.legal.min && hi <= effect.legal.max && lo <= hi)) {
        throw InputError(file, key,
                         "expected lower <= upper within " + range + ", got [" + FormatExact(lo) +
                             ", " + FormatExact(hi) + "]");
      }
      bounds.continuous[k] = {lo, hi};
    } else if (key == latency.key) {
      const std::string range = "whole numbers in [" + FormatExact(latency.legal.min) + ", " +
                                FormatExact(latency.legal.max) + "]";
      if (!value.is_array() || value.empty()) {
        throw InputError(file, key,
                         "expected a non-empty array of " + range + ", got " + Describe(value));
      }
      bounds.latency.clear();
      for (const auto& d : value) {
        if (!d.is_number_integer() ||
            !latency.legal.Contains(static_cast<double>(d.get<long long>()))) {
          throw InputError(file, key, "expected " + range + ", got " + Describe(d));
        }
        bounds.latency.push_back(static_cast<int>(d.get<long long>()));
      }
      std::sort(bounds.latency.begin(), bounds.latency.end());
      bounds.latency.erase(std::unique(bounds.latency.begin(), bounds.latency.end()),
                           bounds.latency.end());
    } else {
      std::string known;
      for (Effect e : kFitEffects) known += std::string(EffectInfo(e).key) + ", ";
      throw InputError(file, key,
                       "unknown key: expected one of " + known + std::string(latency.key));
    }
  }
  return bounds;
}

FitBounds ReadFitBounds(const std::filesystem::path& path) {
  return ParseFitBounds(ReadJsonFile(path), path.string());
}

FitNumbers PaperTarget(const std::filesystem::path& paper_file) {
  const PaperTables paper = ReadPaperTables(paper_file);
  const PaperExperiment* exp1 = paper.Find("exp1");
  if (exp1 == nullptr) {
    throw InputError(paper_file.string(), "experiments.exp1",
                     "expected the paper's exp1 (Tables 4-5)");
  }
  FitNumbers target{};
  for (int j = 0; j < kJoints; ++j) {
    const auto settling = exp1->settling_time.at("abftsmc")[j];
    const auto rmse = exp1->rmse.at("abftsmc")[j];
    const std::string field = "experiments.exp1.*.abftsmc[" + std::to_string(j) + "]";
    if (!settling || !(*settling > 0.0) || !rmse || !(*rmse > 0.0)) {
      throw InputError(paper_file.string(), field,
                       "expected a positive settling time and RMSE to fit on");
    }
    target[j] = *settling;
    target[3 + j] = *rmse;
  }
  return target;
}

nlohmann::json WithPoint(nlohmann::json document, const FitPoint& point) {
  WritePoint(document, point);
  return document;
}

void SetPoint(const FitPoint& point, PlantEffects& plant, SensorConfig& sensors) {
  for (int k = 0; k < kFitDimensions; ++k) SetEffect(kFitEffects[k], point.x[k], plant, sensors);
  SetEffect(kFitLatency, point.latency, plant, sensors);
}

FitEvaluation EvaluatePoint(const std::filesystem::path& scenario_file, const FitNumbers& target,
                            const FitPoint& point) {
  return Evaluator(scenario_file, target)(point);
}

std::string ProfileVerdict(const Profile& profile, double best_value, double best_objective) {
  double left = -1.0;   // the largest rise below the fit; -1: the fit is at the lower end
  double right = -1.0;  // above it; -1: at the upper end
  for (size_t i = 0; i < profile.values.size(); ++i) {
    const double rise = profile.objective[i] - best_objective;
    if (profile.values[i] < best_value) left = std::max(left, rise);
    if (profile.values[i] > best_value) right = std::max(right, rise);
  }
  if (profile.values.size() <= 1) return "held fixed";
  const bool at_lower = left == -1.0;
  const bool at_upper = right == -1.0;
  const double rise = std::max(kProfileRise, kProfileRelativeRise * best_objective);
  const bool rises_left = left >= rise;
  const bool rises_right = right >= rise;
  if (rises_left && rises_right) return "identified";
  if (at_lower && rises_right) return "at its lower bound";
  if (at_upper && rises_left) return "at its upper bound";
  if (rises_left || rises_right) return "bounded on one side only";
  return "flat";
}

FitResult FitRealArm(const std::filesystem::path& scenario_file, const FitNumbers& target,
                     const FitBounds& bounds, const FitOptions& options) {
  const Evaluator evaluate(scenario_file, target);
  FitResult r;
  r.target = target;
  const int threads = options.jobs;

  // Which dimensions are free (lower < upper); fixed ones sit at their value.
  std::vector<int> free;
  for (int k = 0; k < kFitDimensions; ++k) {
    if (bounds.continuous[k].lower < bounds.continuous[k].upper) free.push_back(k);
  }
  const std::vector<int>& grid = bounds.latency;
  const int starts = std::max(1, options.starts);

  r.start = kHandPickedProfile;
  r.at_start = evaluate(r.start);
  r.evaluations += 1;
  Say(options,
      "identify: at the hand-picked mid-range values J = " + FormatFixed(r.at_start.objective, 4));

  // 1. Latin hypercube per latency, all in parallel.
  std::vector<FitPoint> lhs;
  for (int d : grid) {
    for (const auto& u : LatinHypercube(starts, options.seed, d)) {
      FitPoint p;
      p.latency = d;
      for (int k = 0; k < kFitDimensions; ++k) p.x[k] = FromUnit(bounds.continuous[k], u[k]);
      lhs.push_back(p);
    }
  }
  std::vector<FitEvaluation> lhs_values(lhs.size());
  RunJobs(lhs.size(), JobThreads(threads, lhs.size()),
          [&](size_t i) { lhs_values[i] = evaluate(lhs[i]); });
  r.evaluations += static_cast<int>(lhs.size());
  Say(options, "identify: " + std::to_string(lhs.size()) + " Latin-hypercube starts done");

  // 2. Nelder-Mead per latency from its best start, one job per latency.
  std::vector<SearchDimension> box;
  for (int k : free)
    box.push_back({bounds.continuous[k].lower, bounds.continuous[k].upper, SearchScale::kLinear});
  std::vector<FitPoint> searched(grid.size());
  std::vector<double> searched_value(grid.size());
  RunJobs(grid.size(), JobThreads(threads, grid.size()), [&](size_t g) {
    size_t best = g * starts;
    for (size_t i = g * starts; i < (g + 1) * starts; ++i) {
      if (lhs_values[i].objective < lhs_values[best].objective) best = i;
    }
    FitPoint point = lhs[best];
    double value = lhs_values[best].objective;
    if (!free.empty() && options.budget > 0) {
      std::vector<double> start;
      for (int k : free) start.push_back(point.x[k]);
      NelderMeadOptions nm;
      nm.budget = options.budget;
      nm.seed = options.seed * 1000003ULL + static_cast<std::uint64_t>(grid[g]);
      const NelderMeadResult m = MinimizeNelderMead(
          [&](std::span<const double> x) {
            FitPoint p = point;
            for (size_t i = 0; i < free.size(); ++i) p.x[free[i]] = x[i];
            return evaluate(p).objective;
          },
          start, box, nm);
      if (m.value < value) {
        for (size_t i = 0; i < free.size(); ++i) point.x[free[i]] = m.x[i];
        value = m.value;
      }
    }
    searched[g] = point;
    searched_value[g] = value;
  });
  r.evaluations += static_cast<int>(grid.size()) * (free.empty() ? 0 : options.budget);
  r.best_per_latency = searched_value;
  size_t winner = 0;
  for (size_t g = 1; g < grid.size(); ++g) {
    if (searched_value[g] < searched_value[winner]) winner = g;
  }
  for (size_t g = 0; g < grid.size(); ++g) {
    Say(options, "identify: latency " + std::to_string(grid[g]) +
                     " samples: best J = " + FormatFixed(searched_value[g], 4));
  }

  // 3. Rounded to the files' precision, and scored there.
  r.best = searched[winner];
  for (int k = 0; k < kFitDimensions; ++k) {
    r.best.x[k] = std::clamp(Round(r.best.x[k], kFitDecimals[k]), bounds.continuous[k].lower,
                             bounds.continuous[k].upper);
  }
  r.at_best = evaluate(r.best);
  r.evaluations += 1;
  Say(options, "identify: fit J = " + FormatFixed(r.at_best.objective, 4));

  // 4. Profiles: each parameter across its whole range, the others at the fit.
  std::vector<FitPoint> profile_points;
  std::vector<size_t> owner;
  const int n = std::max(2, options.profile_points);
  for (int k = 0; k < kFitDimensions; ++k) {
    Profile p;
    p.key = EffectInfo(kFitEffects[k]).key;
    const FitBound& b = bounds.continuous[k];
    const int count = b.lower < b.upper ? n : 1;
    for (int i = 0; i < count; ++i) {
      FitPoint q = r.best;
      q.x[k] = count == 1 ? b.lower : b.lower + (b.upper - b.lower) * i / (count - 1);
      p.values.push_back(q.x[k]);
      profile_points.push_back(q);
      owner.push_back(r.profiles.size());
    }
    r.profiles.push_back(p);
  }
  Profile latency{std::string(EffectInfo(kFitLatency).key), {}, {}, ""};
  for (int d : grid) {
    FitPoint q = r.best;
    q.latency = d;
    latency.values.push_back(d);
    profile_points.push_back(q);
    owner.push_back(r.profiles.size());
  }
  r.profiles.push_back(latency);
  std::vector<double> profile_values(profile_points.size());
  RunJobs(profile_points.size(), JobThreads(threads, profile_points.size()),
          [&](size_t i) { profile_values[i] = evaluate(profile_points[i]).objective; });
  r.evaluations += static_cast<int>(profile_points.size());
  for (size_t i = 0; i < profile_points.size(); ++i)
    r.profiles[owner[i]].objective.push_back(profile_values[i]);
  for (size_t k = 0; k < r.profiles.size(); ++k) {
    Profile& p = r.profiles[k];
    const double at = k < kFitDimensions ? r.best.x[k] : r.best.latency;
    // Insert the fit itself, so that the profile shows its minimum.
    const auto pos = std::lower_bound(p.values.begin(), p.values.end(), at);
    if (pos == p.values.end() || *pos != at) {
      const auto i = pos - p.values.begin();
      p.values.insert(pos, at);
      p.objective.insert(p.objective.begin() + i, r.at_best.objective);
    }
    p.verdict = ProfileVerdict(p, at, r.at_best.objective);
  }
  Say(options, "identify: profiles done (" + std::to_string(profile_points.size()) + " runs)");
  return r;
}

}  // namespace eodbench
