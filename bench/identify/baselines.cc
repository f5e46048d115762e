#include "bench/identify/baselines.h"

#include <algorithm>
#include <array>
#include <barrier>
#include <cmath>
#include <numeric>
#include <optional>
#include <span>
#include <thread>

#include "bench/io/counter_random.h"
#include "bench/io/demand.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"
#include "bench/scenario/scenario.h"
#include "bench/tuning/nelder_mead.h"

namespace eodbench {
namespace {

void Say(const BaselineOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

double RoundSignificant(double value, int digits) {
  if (value == 0.0 || !std::isfinite(value)) return value;
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
  const double scale = std::pow(10.0, digits - 1 - exponent);
  return std::round(value * scale) / scale;
}

// J_j = log²(T_j / T_j^paper) + log²(R_j / R_j^paper): joint j's share of J.
double JointObjective(const FitEvaluation& e, int j) {
  if (!e.ok) return kFailedObjective;
  return e.log_ratio[j] * e.log_ratio[j] + e.log_ratio[3 + j] * e.log_ratio[3 + j];
}

// The searched coordinates: parameter k of the box is x[k] (shared), or x[j * n + k] for joint j
// of n parameters (per joint), so that joint j's gains are one contiguous block.
class Layout {
 public:
  Layout(const TuningBox& box, bool per_joint) : box_(box), per_joint_(per_joint) {}

  size_t size() const { return box_.size() * (per_joint_ ? kJoints : 1); }
  const TunedParameter& dimension(size_t i) const { return box_[i % box_.size()]; }
  std::string name(size_t i) const {
    const std::string& n = dimension(i).name;
    return per_joint_ ? n + "[" + std::to_string(i / box_.size()) + "]" : n;
  }

  // The point as overrides in the --params form.
  nlohmann::json Gains(std::span<const double> x) const {
    nlohmann::json gains = nlohmann::json::object();
    const size_t n = box_.size();
    for (size_t k = 0; k < n; ++k) {
      if (!per_joint_) {
        gains[box_[k].name] = x[k];
        continue;
      }
      nlohmann::json values = nlohmann::json::array();
      for (int j = 0; j < kJoints; ++j) values.push_back(x[j * n + k]);
      gains[box_[k].name] = values;
    }
    return gains;
  }

  void Set(std::span<const double> x, ParameterList& parameters) const {
    const size_t n = box_.size();
    for (size_t k = 0; k < n; ++k) {
      std::vector<double>& value = FindParameter(parameters, box_[k].name)->value;
      value.clear();
      for (int j = 0; j < (per_joint_ ? kJoints : 1); ++j) value.push_back(x[j * n + k]);
    }
  }

 private:
  const TuningBox& box_;
  bool per_joint_;
};

// One evaluation: the law's defaults with the point's values in place, built and simulated.
class Evaluator {
 public:
  Evaluator(const PreparedScenario& exp1, const LawEntry& entry, const FitNumbers& target)
      : exp1_(exp1), entry_(entry), target_(target), defaults_(entry.law.defaults()) {}

  FitEvaluation operator()(const ParameterList& parameters) const {
    FitEvaluation e;
    std::unique_ptr<Controller> controller;
    try {
      controller = entry_.law.make(parameters, exp1_.Context());
    } catch (const std::invalid_argument&) {
      return e;  // a combination the law refuses scores as a diverged run
    }
    std::vector<JointMetrics> metrics;
    RunResult result;
    try {
      result = SimulateAndScore(exp1_, *controller, &metrics, TraceDetail::kMetrics);
    } catch (const MujocoError&) {
      return e;
    }
    if (result.status != RunStatus::kOk || metrics.size() != kJoints) return e;
    e.ok = true;
    e.objective = 0.0;
    for (int j = 0; j < kJoints; ++j) {
      const JointTrackingMetrics& m = metrics[j].tracking;
      e.settled[j] = m.settling_time.has_value();
      e.ours[j] = m.settling_time.value_or(exp1_.scenario.duration);
      e.ours[3 + j] = m.rmse_10s;
    }
    for (size_t k = 0; k < e.ours.size(); ++k) {
      e.log_ratio[k] = std::log(std::max(e.ours[k], 1e-9) / target_[k]);
      e.objective += e.log_ratio[k] * e.log_ratio[k];
    }
    if (!std::isfinite(e.objective)) e = FitEvaluation{};
    return e;
  }

  FitEvaluation operator()(const Layout& layout, std::span<const double> x) const {
    ParameterList p = defaults_;
    layout.Set(x, p);
    return (*this)(p);
  }

  FitEvaluation operator()(const nlohmann::json& gains) const {
    ParameterList p = defaults_;
    ApplyOverrides(p, gains, "gains", "");
    return (*this)(p);
  }

 private:
  const PreparedScenario& exp1_;
  const LawEntry& entry_;
  FitNumbers target_;
  ParameterList defaults_;
};

// Latin hypercube in the unit cube: point i of n has, in dimension k, the stratum perm_k(i)
// and a uniform position inside it, both drawn from the counter-based generator for
// (seed, i, "baseline/<law>/<coordinate>"): a pure function of the four.
std::vector<std::vector<double>> LatinHypercube(int n, std::uint64_t seed, const std::string& law,
                                                const Layout& layout) {
  std::vector<std::vector<double>> points(n, std::vector<double>(layout.size()));
  for (size_t k = 0; k < layout.size(); ++k) {
    const std::vector<double> column =
        LatinHypercubeCoordinate(n, seed, "baseline/" + law + "/" + layout.name(k));
    for (int i = 0; i < n; ++i) points[i][k] = column[i];
  }
  return points;
}

// Indices 0..values.size()-1 by increasing value, ties by index.
std::vector<size_t> Ranking(const std::vector<double>& values) {
  std::vector<size_t> rank(values.size());
  std::iota(rank.begin(), rank.end(), 0);
  std::stable_sort(rank.begin(), rank.end(),
                   [&](size_t a, size_t b) { return values[a] < values[b]; });
  return rank;
}

// Three Nelder-Mead searches in lock step, one per joint over its block of `x` (Layout's), that
// share their simulations. MinimizeNelderMead makes exactly `options.budget` evaluations, so
// every search reaches its k-th evaluation once the others have: each waits at a barrier whose
// completion step runs simulation k on the three proposals and gives each search its J_j.
struct JointSearch {
  std::array<std::vector<double>, kJoints> x;  // each joint's best block
  std::array<double, kJoints> value{};         // its J_j
  std::vector<double> run;                     // the simulated point of lowest J
  double run_value = kFailedObjective;         // its J
};
JointSearch SearchJointsInLockStep(const Evaluator& evaluate, const Layout& layout,
                                   std::span<const SearchDimension> block,
                                   const std::vector<double>& start,
                                   const NelderMeadOptions& options) {
  const size_t n = block.size();
  std::vector<double> proposal = start;
  JointSearch r;
  std::array<double, kJoints> share{};
  int simulated = 0;
  auto simulate = [&]() noexcept {
    // A search that ends leaves the barrier (arrive_and_drop): nothing to simulate once all
    // have ended, or if one ended early (it never does) for the rest.
    if (simulated++ >= options.budget) return;
    const FitEvaluation e = evaluate(layout, proposal);
    for (int j = 0; j < kJoints; ++j) share[j] = JointObjective(e, j);
    if (r.run.empty() || e.objective < r.run_value) {
      r.run = proposal;
      r.run_value = e.objective;
    }
  };
  std::barrier sync(kJoints, simulate);
  {
    std::array<std::jthread, kJoints> threads;
    for (int j = 0; j < kJoints; ++j) {
      threads[j] = std::jthread([&, j] {
        NelderMeadOptions nm = options;
        nm.seed = options.seed * kJoints + static_cast<std::uint64_t>(j);
        const NelderMeadResult m = MinimizeNelderMead(
            [&](std::span<const double> y) {
              std::copy(y.begin(), y.end(), proposal.begin() + j * n);
              sync.arrive_and_wait();  // the completion step has simulated
              return share[j];
            },
            std::span<const double>(start).subspan(j * n, n), block, nm);
        r.x[j] = m.x;
        r.value[j] = m.value;
        sync.arrive_and_drop();
      });
    }
  }
  return r;
}

double FromUnit(const TunedParameter& t, double u) {
  if (t.log) return std::exp(std::log(t.lower) + u * (std::log(t.upper) - std::log(t.lower)));
  return t.lower + u * (t.upper - t.lower);
}

}  // namespace

FitNumbers PaperRowTarget(const PaperTables& paper, const std::string& law,
                          const std::string& file) {
  const PaperExperiment* exp1 = paper.Find("exp1");
  if (exp1 == nullptr) {
    throw InputError(file, "experiments.exp1", "expected the paper's exp1 (Tables 4-5)");
  }
  const auto settling = exp1->settling_time.find(law);
  const auto rmse = exp1->rmse.find(law);
  if (settling == exp1->settling_time.end() || rmse == exp1->rmse.end()) {
    throw InputError(file, "experiments.exp1", "expected a row for '" + law + "' to fit on");
  }
  FitNumbers target{};
  for (int j = 0; j < kJoints; ++j) {
    const auto& t = settling->second[j];
    const auto& r = rmse->second[j];
    if (!t || !(*t > 0.0) || !r || !(*r > 0.0)) {
      throw InputError(file, "experiments.exp1.*." + law + "[" + std::to_string(j) + "]",
                       "expected a positive settling time and RMSE to fit on");
    }
    target[j] = *t;
    target[3 + j] = *r;
  }
  return target;
}

TuningBox WidenedBox(const LawEntry& entry, double widening) {
  if (entry.tuning.empty()) {
    throw InputError("--controller", entry.law.name, "has no tuning box: nothing to fit");
  }
  EODBENCH_DEMAND(widening >= 1.0, "the widening of the box is at least 1");
  const ParameterList defaults = entry.law.defaults();
  TuningBox box;
  for (const TunedParameter& t : entry.tuning) {
    const Parameter& p = *FindParameter(defaults, t.name);  // ValidateTuningBox checked it
    double lower = 0.0;
    double upper = 0.0;
    const bool log = t.lower > 0.0;
    if (log) {
      lower = std::max(t.lower / widening, p.min);
      upper = std::min(t.upper * widening, p.max);
    } else {
      const double centre = 0.5 * (t.lower + t.upper);
      const double half = 0.5 * (t.upper - t.lower) * widening;
      lower = std::max(centre - half, p.min);
      upper = std::min(centre + half, p.max);
    }
    box.emplace_back(t.name, lower, upper, log, std::clamp(t.start, lower, upper));
  }
  return box;
}

FitEvaluation EvaluateBaseline(const PreparedScenario& exp1, const LawEntry& entry,
                               const nlohmann::json& gains, const FitNumbers& target) {
  return Evaluator(exp1, entry, target)(gains);
}

BaselineFit FitPaperBaseline(const PreparedScenario& exp1, const std::string& law,
                             const FitNumbers& target, const BaselineOptions& options) {
  const LawEntry& entry = CatalogEntryOrThrow(law, "--controller");
  BaselineFit r;
  r.law = entry.law.name;
  r.target = target;
  r.per_joint = options.per_joint;
  r.box = WidenedBox(entry, options.widening);
  if (options.per_joint) {
    const ParameterList defaults = entry.law.defaults();
    for (const TunedParameter& t : r.box) {
      if (!FindParameter(defaults, t.name)->per_joint) {
        throw InputError(
            "--controller", r.law,
            "'" + t.name + "' takes one value for all joints: fit it with shared gains");
      }
    }
  }
  const Layout layout(r.box, options.per_joint);
  const Evaluator evaluate(exp1, entry, target);
  const int starts = std::max(1, options.starts);
  const int polished = std::clamp(options.polished, 0, starts);
  const std::string say = "identify: " + r.law + " paper-like gains: ";

  // 1. The Latin hypercube, every point simulated.
  std::vector<std::vector<double>> points;
  for (const auto& u : LatinHypercube(starts, options.seed, r.law, layout)) {
    std::vector<double> x(layout.size());
    for (size_t i = 0; i < x.size(); ++i) x[i] = FromUnit(layout.dimension(i), u[i]);
    points.push_back(std::move(x));
  }
  std::vector<FitEvaluation> values(points.size());
  RunJobs(points.size(), JobThreads(options.jobs, points.size()),
          [&](size_t i) { values[i] = evaluate(layout, points[i]); });
  r.evaluations += starts;
  std::vector<double> objective(points.size());
  for (size_t i = 0; i < points.size(); ++i) objective[i] = values[i].objective;
  Say(options, say + std::to_string(starts) + " Latin-hypercube points, best J = " +
                   FormatFixed(objective[Ranking(objective)[0]], 4));

  // 2. The searches, one job each, and the point kept.
  std::vector<SearchDimension> dimensions;
  for (size_t i = 0; i < layout.size(); ++i) {
    const TunedParameter& t = layout.dimension(i);
    dimensions.push_back({t.lower, t.upper, t.log ? SearchScale::kLog : SearchScale::kLinear});
  }
  const bool search = polished > 0 && options.budget > 0;
  // The points the result is chosen from (rounded, then simulated once more).
  std::vector<std::vector<double>> candidates;
  if (!options.per_joint) {
    const std::vector<size_t> rank = Ranking(objective);
    std::vector<NelderMeadResult> found(search ? polished : 0);
    RunJobs(found.size(), JobThreads(options.jobs, found.size()), [&](size_t s) {
      NelderMeadOptions nm;
      nm.budget = options.budget;
      nm.seed = options.seed * 1000003ULL + s;
      found[s] = MinimizeNelderMead(
          [&](std::span<const double> x) { return evaluate(layout, x).objective; }, points[rank[s]],
          dimensions, nm);
    });
    std::vector<double> best = points[rank[0]];
    double best_value = objective[rank[0]];
    for (const NelderMeadResult& m : found) {
      r.polished_objective.push_back(m.value);
      if (m.value < best_value) {
        best = m.x;
        best_value = m.value;
      }
    }
    candidates.push_back(best);
  } else {
    // Joint j's starts: the hypercube's blocks j by increasing J_j.
    const size_t n = r.box.size();
    std::array<std::vector<size_t>, kJoints> rank;
    std::array<std::vector<double>, kJoints> share;
    for (int j = 0; j < kJoints; ++j) {
      for (const FitEvaluation& e : values) share[j].push_back(JointObjective(e, j));
      rank[j] = Ranking(share[j]);
    }
    std::vector<JointSearch> found(search ? polished : 0);
    RunJobs(found.size(), JobThreads(options.jobs, found.size()), [&](size_t s) {
      std::vector<double> start(layout.size());
      for (int j = 0; j < kJoints; ++j) {
        const std::vector<double>& from = points[rank[j][s]];
        std::copy(from.begin() + j * n, from.begin() + (j + 1) * n, start.begin() + j * n);
      }
      NelderMeadOptions nm;
      nm.budget = options.budget;
      nm.seed = options.seed * 1000003ULL + s;
      found[s] =
          SearchJointsInLockStep(evaluate, layout, std::span(dimensions).subspan(0, n), start, nm);
    });
    // Each joint's best block of every search and of the hypercube, put together; and the
    // simulated point of lowest J, in case the weak coupling makes that one better.
    std::vector<double> best(layout.size());
    for (int j = 0; j < kJoints; ++j) {
      const std::vector<double>& from = points[rank[j][0]];
      std::copy(from.begin() + j * n, from.begin() + (j + 1) * n, best.begin() + j * n);
      double best_value = share[j][rank[j][0]];
      for (const JointSearch& f : found) {
        if (f.value[j] < best_value) {
          std::copy(f.x[j].begin(), f.x[j].end(), best.begin() + j * n);
          best_value = f.value[j];
        }
      }
    }
    const size_t best_start = Ranking(objective)[0];
    std::vector<double> run = points[best_start];
    double run_value = objective[best_start];
    for (const JointSearch& f : found) {
      r.polished_objective.push_back(std::accumulate(f.value.begin(), f.value.end(), 0.0));
      if (f.run_value < run_value) {
        run = f.run;
        run_value = f.run_value;
      }
    }
    candidates.push_back(best);
    if (run != best) candidates.push_back(run);
  }
  if (search) r.evaluations += polished * options.budget;
  std::sort(r.polished_objective.begin(), r.polished_objective.end());

  // 3. Rounded to the files' precision, and scored there; the lowest J wins (the first on a
  // tie).
  std::vector<FitEvaluation> scored(candidates.size());
  for (std::vector<double>& c : candidates) {
    for (size_t i = 0; i < c.size(); ++i) {
      const TunedParameter& t = layout.dimension(i);
      c[i] = std::clamp(RoundSignificant(c[i], kBaselineDigits), t.lower, t.upper);
    }
  }
  RunJobs(candidates.size(), JobThreads(options.jobs, candidates.size()),
          [&](size_t i) { scored[i] = evaluate(layout, candidates[i]); });
  r.evaluations += static_cast<int>(candidates.size());
  size_t chosen = 0;
  for (size_t i = 1; i < scored.size(); ++i) {
    if (scored[i].objective < scored[chosen].objective) chosen = i;
  }
  r.gains = layout.Gains(candidates[chosen]);
  r.at_best = scored[chosen];
  Say(options, say + "J = " + FormatFixed(r.at_best.objective, 4) + " (" +
                   std::to_string(r.evaluations) + " simulations)");
  return r;
}

BaselineFit FitPaperBaseline(const nlohmann::json& document, const std::filesystem::path& file,
                             const std::string& law, const FitNumbers& target,
                             const BaselineOptions& options) {
  const PreparedScenario prepared =
      PrepareScenario(ParseScenario(document, file.string(), file.parent_path()));
  return FitPaperBaseline(prepared, law, target, options);
}

std::map<std::string, std::vector<double>> GainRatios(const nlohmann::json& gains,
                                                      const nlohmann::json& reference) {
  // A scalar, or one of three values, as a vector of kJoints.
  auto per_joint = [](const nlohmann::json& v) -> std::optional<std::vector<double>> {
    if (v.is_number()) return std::vector<double>(kJoints, v.get<double>());
    if (!v.is_array() || v.size() != static_cast<size_t>(kJoints)) return std::nullopt;
    std::vector<double> out;
    for (const auto& x : v) {
      if (!x.is_number()) return std::nullopt;
      out.push_back(x.get<double>());
    }
    return out;
  };
  std::map<std::string, std::vector<double>> ratios;
  for (const auto& [key, value] : gains.items()) {
    if (!reference.contains(key)) continue;
    const auto a = per_joint(value);
    const auto b = per_joint(reference[key]);
    if (!a || !b) continue;
    std::vector<double>& r = ratios[key];
    for (int j = 0; j < kJoints; ++j) r.push_back((*a)[j] / (*b)[j]);
    if (value.is_number() && reference[key].is_number()) r.resize(1);
  }
  return ratios;
}

}  // namespace eodbench
