#include "bench/identify/identify.h"

#include <algorithm>
#include <atomic>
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
    static constexpr std::array<SettlingReading, 1> kBenchmarks = {SettlingReading::kStays};
    return Readings(point, kBenchmarks).front().at;
  }

  // The objective under each reading; kStays is the benchmark's settling_time.
  std::vector<ReadingEvaluation> Readings(const FitPoint& point,
                                          std::span<const SettlingReading> readings) const {
    std::vector<ReadingEvaluation> out;
    for (SettlingReading r : readings) out.push_back({r, FitEvaluation{}});
    Scenario scenario = base_;
    SetPoint(point, scenario.plant, scenario.sensors);
    const PreparedScenario prepared = PrepareScenario(std::move(scenario), &WorkerModels());
    const RunPlan built = MakeRunPlan(prepared, {.law = "abftsmc"});
    std::vector<JointMetrics> metrics;
    RunResult result;
    try {
      result = SimulateAndScore(prepared, *built.controller, &metrics, TraceDetail::kMetrics);
    } catch (const MujocoError&) {
      return out;
    }
    if (result.status != RunStatus::kOk || metrics.size() != kJoints) return out;
    std::array<std::vector<double>, kJoints> qd;
    std::array<std::vector<double>, kJoints> q;
    const bool others = readings.size() != 1 || readings[0] != SettlingReading::kStays;
    if (others) {
      constexpr double kDeg = 180.0 / M_PI;
      for (int j = 0; j < kJoints; ++j) {
        for (size_t i = 0; i < result.trace.rows(); ++i) {
          qd[j].push_back(result.trace.qd[i][j] * kDeg);
          q[j].push_back(result.trace.q[i][j] * kDeg);
        }
      }
    }
    for (ReadingEvaluation& r : out) {
      FitEvaluation& e = r.at;
      e.ok = true;
      e.objective = 0.0;
      for (int j = 0; j < kJoints; ++j) {
        const JointTrackingMetrics& m = metrics[j].tracking;
        const std::optional<double> settling =
            r.reading == SettlingReading::kStays
                ? m.settling_time
                : SettlingUnder(r.reading, result.trace.t, qd[j], q[j]);
        e.settled[j] = settling.has_value();
        e.ours[j] = settling.value_or(prepared.scenario.duration);
        e.ours[3 + j] = m.rmse_10s;
      }
      for (size_t k = 0; k < e.ours.size(); ++k) {
        e.log_ratio[k] = std::log(std::max(e.ours[k], 1e-9) / target_[k]);
        e.objective += e.log_ratio[k] * e.log_ratio[k];
      }
      if (!std::isfinite(e.objective)) e = FitEvaluation{};
    }
    return out;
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
    const std::vector<double> column = LatinHypercubeCoordinate(
        n, seed,
        "identify/d" + std::to_string(latency) + "/" + std::string(EffectInfo(kFitEffects[k]).key));
    for (int i = 0; i < n; ++i) points[i][k] = column[i];
  }
  return points;
}

double FromUnit(const FitBound& b, double u) { return b.lower + u * (b.upper - b.lower); }

}  // namespace

FitEvaluation EvaluatePoint(const std::filesystem::path& scenario_file, const FitNumbers& target,
                            const FitPoint& point) {
  return Evaluator(scenario_file, target)(point);
}

namespace {

// Evaluations are counted as they are made, from any thread; the count is the same for any
// thread count because every search spends a fixed budget.
class CountedObjective {
 public:
  explicit CountedObjective(const PointObjective& objective) : objective_(objective) {}
  FitEvaluation operator()(const FitPoint& point) const {
    count_.fetch_add(1, std::memory_order_relaxed);
    return objective_(point);
  }
  double J(const FitPoint& point) const { return (*this)(point).objective; }
  int count() const { return count_.load(); }

 private:
  const PointObjective& objective_;
  mutable std::atomic<int> count_{0};
};

// A search over some of the continuous dimensions at a fixed latency: Nelder-Mead from `from`
// over `dims` of the box, returning the better of `from` (scored `from_value`) and its result.
struct Searched {
  FitPoint point;
  double value = kFailedObjective;
};

Searched Polish(const CountedObjective& evaluate, const FitBounds& bounds, const FitPoint& from,
                double from_value, const std::vector<int>& dims, int budget, double step,
                std::uint64_t seed) {
  Searched r{from, from_value};
  if (dims.empty() || budget <= 0) return r;
  std::vector<SearchDimension> box;
  std::vector<double> start;
  for (int k : dims) {
    box.push_back({bounds.continuous[k].lower, bounds.continuous[k].upper, SearchScale::kLinear});
    start.push_back(from.x[k]);
  }
  NelderMeadOptions nm;
  nm.budget = budget;
  nm.seed = seed;
  nm.initial_step = step;
  const NelderMeadResult m = MinimizeNelderMead(
      [&](std::span<const double> x) {
        FitPoint p = from;
        for (size_t i = 0; i < dims.size(); ++i) p.x[dims[i]] = x[i];
        return evaluate.J(p);
      },
      start, box, nm);
  if (m.value < r.value) {
    for (size_t i = 0; i < dims.size(); ++i) r.point.x[dims[i]] = m.x[i];
    r.value = m.value;
  }
  return r;
}

std::uint64_t SeedOf(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return seed * 1000003ULL + a * 7919ULL + b;
}

// The distance of two points in the box's unit coordinates, over the free dimensions.
double UnitDistance(const FitBounds& bounds, const std::vector<int>& free, const FitPoint& a,
                    const FitPoint& b) {
  double sum = 0.0;
  for (int k : free) {
    const double side = bounds.continuous[k].upper - bounds.continuous[k].lower;
    const double d = (a.x[k] - b.x[k]) / side;
    sum += d * d;
  }
  return std::sqrt(sum);
}

// Below this unit distance two polished points are the same minimum, no path checked.
constexpr double kSamePoint = 0.02;
// Fractions of the path between two minima where a barrier is looked for.
constexpr std::array<double, 3> kPathFractions = {0.25, 0.5, 0.75};

FitPoint Rounded(FitPoint p, const FitBounds& bounds) {
  for (int k = 0; k < kFitDimensions; ++k) {
    p.x[k] = std::clamp(Round(p.x[k], kFitDecimals[k]), bounds.continuous[k].lower,
                        bounds.continuous[k].upper);
  }
  return p;
}

// The values whose J is inside the band: their range, widened to hold `at` (the fit's value,
// inside by construction), and whether every value is inside.
struct InBand {
  double min = 0.0;
  double max = 0.0;
  bool all = true;
};
InBand ValuesInBand(const std::vector<double>& values, const std::vector<double>& objective,
                    double at, double threshold) {
  InBand band{at, at, true};
  for (size_t i = 0; i < values.size(); ++i) {
    if (objective[i] <= threshold) {
      band.min = std::min(band.min, values[i]);
      band.max = std::max(band.max, values[i]);
    } else {
      band.all = false;
    }
  }
  return band;
}

// One parameter's profile being built: value -> (J re-optimised, where).
struct ProfileRow {
  double value;
  double objective;
  FitPoint argmin;
};

}  // namespace

FitResult FitObjective(const PointObjective& objective, const FitNumbers& target,
                       const FitBounds& bounds, const FitOptions& options, const FitPoint& start) {
  const CountedObjective evaluate(objective);
  FitResult r;
  r.target = target;
  const int threads = options.jobs;
  const double delta = options.delta;

  std::vector<int> free;  // dimensions with lower < upper; fixed ones sit at their value
  for (int k = 0; k < kFitDimensions; ++k) {
    if (bounds.continuous[k].lower < bounds.continuous[k].upper) free.push_back(k);
  }
  const std::vector<int>& grid = bounds.latency;
  const int starts = std::max(1, options.starts);

  r.start = start;
  r.at_start = evaluate(r.start);
  Say(options, "identify: at the hand-picked values J = " + FormatFixed(r.at_start.objective, 4));

  // 1. Multistart: a Latin hypercube per latency, every start polished, all in parallel.
  std::vector<FitPoint> lhs;
  for (int d : grid) {
    for (const auto& u : LatinHypercube(starts, options.seed, d)) {
      FitPoint p;
      p.latency = d;
      for (int k = 0; k < kFitDimensions; ++k) p.x[k] = FromUnit(bounds.continuous[k], u[k]);
      lhs.push_back(p);
    }
  }
  std::vector<Searched> polished(lhs.size());
  std::atomic<int> done{0};
  RunJobs(lhs.size(), JobThreads(threads, lhs.size()), [&](size_t i) {
    polished[i] = Polish(evaluate, bounds, lhs[i], evaluate.J(lhs[i]), free, options.budget, 0.15,
                         SeedOf(options.seed, 1, i));
    const int n = ++done;
    if (n % std::max<size_t>(1, lhs.size() / 4) == 0 || n == static_cast<int>(lhs.size())) {
      Say(options, "identify: multistart " + std::to_string(n) + "/" + std::to_string(lhs.size()) +
                       " starts polished");
    }
  });
  r.polished = static_cast<int>(lhs.size());
  // The finalists: the best polished points (ties by index), each polished further.
  {
    std::vector<size_t> order(polished.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return polished[a].value < polished[b].value; });
    order.resize(
        std::min<size_t>(order.size(), static_cast<size_t>(std::max(0, options.finalists))));
    RunJobs(order.size(), JobThreads(threads, order.size()), [&](size_t f) {
      const size_t i = order[f];
      polished[i] = Polish(evaluate, bounds, polished[i].point, polished[i].value, free,
                           options.final_budget, 0.05, SeedOf(options.seed, 3, i));
    });
    Say(options, "identify: the best " + std::to_string(order.size()) + " polished further");
  }
  size_t winner = 0;
  for (size_t i = 1; i < polished.size(); ++i) {
    if (polished[i].value < polished[winner].value) winner = i;
  }
  const double best_value = polished[winner].value;
  r.best_unrounded = best_value;

  // 2. The fit: the best, rounded to the files' precision and scored there.
  r.best = Rounded(polished[winner].point, bounds);
  r.at_best = evaluate(r.best);
  Say(options, "identify: fit J = " + FormatFixed(r.at_best.objective, 4) + " (" +
                   FormatFixed(best_value, 4) + " before rounding)");
  const double threshold = std::min(r.at_best.objective, best_value) + delta;
  r.threshold = threshold;

  // 3. Basins among the polished starts within Δ of the best, best first.
  std::vector<size_t> candidates;
  for (size_t i = 0; i < polished.size(); ++i) {
    if (polished[i].value <= best_value + delta) candidates.push_back(i);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](size_t a, size_t b) { return polished[a].value < polished[b].value; });
  for (size_t c : candidates) {
    const Searched& s = polished[c];
    bool joined = false;
    for (Basin& basin : r.basins) {
      bool same = UnitDistance(bounds, free, basin.point, s.point) < kSamePoint;
      if (!same) {
        // The path from the basin's best to this point, at the basin's latency.
        std::vector<FitPoint> path;
        FitPoint end = s.point;
        end.latency = basin.point.latency;
        path.push_back(end);
        for (double f : kPathFractions) {
          FitPoint p = basin.point;
          for (int k : free) p.x[k] += f * (s.point.x[k] - basin.point.x[k]);
          path.push_back(p);
        }
        std::vector<double> values(path.size());
        RunJobs(path.size(), JobThreads(threads, path.size()),
                [&](size_t i) { values[i] = evaluate.J(path[i]); });
        const double ends = std::max(basin.at.objective, std::min(values[0], s.value));
        const double barrier = *std::max_element(values.begin() + 1, values.end());
        same = barrier <= ends + delta;
      }
      if (same) {
        if (std::find(basin.latencies.begin(), basin.latencies.end(), s.point.latency) ==
            basin.latencies.end()) {
          basin.latencies.push_back(s.point.latency);
          std::sort(basin.latencies.begin(), basin.latencies.end());
        }
        ++basin.starts;
        joined = true;
        break;
      }
    }
    if (!joined) {
      Basin basin;
      basin.point = s.point;
      basin.at = evaluate(s.point);
      basin.latencies = {s.point.latency};
      basin.starts = 1;
      r.basins.push_back(basin);
    }
  }
  Say(options, "identify: " + std::to_string(candidates.size()) + " polished starts within " +
                   FormatExact(delta) + " of the best, in " + std::to_string(r.basins.size()) +
                   " basin(s)");

  // The re-optimisation at one value of parameter k: from the best of the warm starts (each
  // with x_k = value), a Nelder-Mead over the other free dimensions at that start's latency.
  auto reoptimise = [&](int k, double value, std::vector<FitPoint> warm, std::uint64_t seed) {
    Searched best;
    for (FitPoint& w : warm) {
      w.x[k] = value;
      const double v = evaluate.J(w);
      if (v < best.value) best = {w, v};
    }
    std::vector<int> others;
    for (int f : free) {
      if (f != k) others.push_back(f);
    }
    return Polish(evaluate, bounds, best.point, best.value, others, options.profile_budget, 0.1,
                  seed);
  };
  auto basin_points = [&]() {
    std::vector<FitPoint> points;
    for (const Basin& b : r.basins) points.push_back(b.point);
    return points;
  };

  // 4. Profiles of the continuous parameters: from the fit outwards along a grid, each point
  //    warm-started from its inner neighbour and every basin; one job per parameter and side.
  const int n = std::max(2, options.profile_points);
  std::vector<std::vector<ProfileRow>> rows(kFitDimensions);
  std::vector<size_t> centre(kFitDimensions, 0);
  for (int k = 0; k < kFitDimensions; ++k) {
    const FitBound& b = bounds.continuous[k];
    std::vector<double> values;
    if (b.lower < b.upper) {
      for (int i = 0; i < n; ++i) values.push_back(b.lower + (b.upper - b.lower) * i / (n - 1));
    }
    values.push_back(r.best.x[k]);
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end(),
                             [](double a, double c) { return std::abs(a - c) < 1e-12; }),
                 values.end());
    for (double v : values) rows[k].push_back({v, kFailedObjective, r.best});
    centre[k] = static_cast<size_t>(std::min_element(values.begin(), values.end(),
                                                     [&](double a, double c) {
                                                       return std::abs(a - r.best.x[k]) <
                                                              std::abs(c - r.best.x[k]);
                                                     }) -
                                    values.begin());
    rows[k][centre[k]] = {r.best.x[k], r.at_best.objective, r.best};
  }
  std::vector<std::pair<int, int>> chains;  // (parameter, side: -1 left, +1 right)
  for (int k : free) {
    chains.emplace_back(k, -1);
    chains.emplace_back(k, +1);
  }
  RunJobs(chains.size(), JobThreads(threads, chains.size()), [&](size_t c) {
    const auto [k, side] = chains[c];
    std::vector<ProfileRow>& row = rows[k];
    for (long i = static_cast<long>(centre[k]) + side; i >= 0 && i < static_cast<long>(row.size());
         i += side) {
      std::vector<FitPoint> warm = basin_points();
      warm.insert(warm.begin(), row[i - side].argmin);
      const Searched s = reoptimise(k, row[i].value, warm, SeedOf(options.seed, 2 + k, i));
      row[i].objective = s.value;
      row[i].argmin = s.point;
    }
  });
  Say(options, "identify: profiles on the grid done");

  // 5. Each end of {θ : profile ≤ threshold} refined by bisection between the outermost value
  //    inside and the next one outside; one job per parameter and side.
  std::vector<std::vector<ProfileRow>> added(chains.size());
  std::vector<double> ends(chains.size());
  RunJobs(chains.size(), JobThreads(threads, chains.size()), [&](size_t c) {
    const auto [k, side] = chains[c];
    const std::vector<ProfileRow>& row = rows[k];
    long inside = static_cast<long>(centre[k]);
    for (long i = inside; i >= 0 && i < static_cast<long>(row.size()); i += side) {
      if (row[i].objective <= threshold) inside = i;
    }
    const long outside = inside + side;
    if (outside < 0 || outside >= static_cast<long>(row.size())) {
      ends[c] = side < 0 ? bounds.continuous[k].lower : bounds.continuous[k].upper;
      return;
    }
    ProfileRow in = row[inside];
    ProfileRow out = row[outside];
    for (int step = 0; step < options.refine; ++step) {
      const double mid = 0.5 * (in.value + out.value);
      std::vector<FitPoint> warm = basin_points();
      warm.insert(warm.begin(), in.argmin);
      const Searched s = reoptimise(k, mid, warm, SeedOf(options.seed, 20 + k, step));
      const ProfileRow m{mid, s.value, s.point};
      added[c].push_back(m);
      (s.value <= threshold ? in : out) = m;
    }
    ends[c] = in.value +
              (threshold - in.objective) / (out.objective - in.objective) * (out.value - in.value);
  });

  // 6. Slices, for comparison: each parameter on the same grid, the others held at the fit.
  std::vector<std::pair<int, size_t>> slice_points;
  for (int k : free) {
    for (size_t i = 0; i < rows[k].size(); ++i) slice_points.emplace_back(k, i);
  }
  std::vector<double> slice_values(slice_points.size());
  RunJobs(slice_points.size(), JobThreads(threads, slice_points.size()), [&](size_t i) {
    FitPoint p = r.best;
    p.x[slice_points[i].first] = rows[slice_points[i].first][slice_points[i].second].value;
    slice_values[i] = evaluate.J(p);
  });

  // The continuous profiles assembled, with their ranges and verdicts.
  for (int k = 0; k < kFitDimensions; ++k) {
    const EffectEntry& effect = EffectInfo(kFitEffects[k]);
    Profile p;
    p.key = effect.key;
    std::vector<ProfileRow> all = rows[k];
    for (size_t c = 0; c < chains.size(); ++c) {
      if (chains[c].first == k) all.insert(all.end(), added[c].begin(), added[c].end());
    }
    std::stable_sort(all.begin(), all.end(),
                     [](const ProfileRow& a, const ProfileRow& b) { return a.value < b.value; });
    for (const ProfileRow& row : all) {
      p.values.push_back(row.value);
      p.objective.push_back(row.objective);
      p.argmin.push_back(row.argmin);
    }
    const bool flat = ValuesInBand(p.values, p.objective, r.best.x[k], threshold).all;
    p.identified_min = p.identified_max = r.best.x[k];
    for (size_t c = 0; c < chains.size(); ++c) {
      if (chains[c].first != k) continue;
      (chains[c].second < 0 ? p.identified_min : p.identified_max) = ends[c];
    }
    const FitBound& searched = bounds.continuous[k];
    p.verdict = RangeVerdict(p.identified_min, p.identified_max, searched, effect.prior, flat);
    // The slice read the same way, on its grid (no refinement: grid resolution).
    for (size_t i = 0; i < slice_points.size(); ++i) {
      if (slice_points[i].first != k) continue;
      p.slice_values.push_back(rows[k][slice_points[i].second].value);
      p.slice.push_back(slice_values[i]);
    }
    const InBand slice = ValuesInBand(p.slice_values, p.slice, r.best.x[k], threshold);
    p.slice_verdict = RangeVerdict(slice.min, slice.max, searched, effect.prior, slice.all);
    r.profiles.push_back(std::move(p));
  }

  // 7. The latency's profile: at each latency of the grid, the best of the polished starts
  //    there, the fit and every basin moved there, polished once more with a finalist's budget
  //    (a latency is a whole search of the other five, not one coordinate among them).
  {
    const EffectEntry& effect = EffectInfo(kFitLatency);
    std::vector<Searched> at(grid.size());
    RunJobs(grid.size(), JobThreads(threads, grid.size()), [&](size_t g) {
      Searched best;
      for (size_t i = 0; i < polished.size(); ++i) {
        if (polished[i].point.latency == grid[g] && polished[i].value < best.value)
          best = polished[i];
      }
      if (grid[g] == r.best.latency) {
        at[g] = {r.best, r.at_best.objective};
        return;
      }
      std::vector<FitPoint> moved = basin_points();
      moved.insert(moved.begin(), r.best);
      for (FitPoint& m : moved) {
        m.latency = grid[g];
        const double v = evaluate.J(m);
        if (v < best.value) best = {m, v};
      }
      at[g] = Polish(evaluate, bounds, best.point, best.value, free, options.final_budget, 0.1,
                     SeedOf(options.seed, 40, g));
    });
    Profile p;
    p.key = effect.key;
    for (size_t g = 0; g < grid.size(); ++g) {
      const double value = grid[g] == r.best.latency ? r.at_best.objective : at[g].value;
      p.values.push_back(grid[g]);
      p.objective.push_back(value);
      p.argmin.push_back(grid[g] == r.best.latency ? r.best : at[g].point);
      r.best_per_latency.push_back(value);
      FitPoint q = r.best;
      q.latency = grid[g];
      p.slice_values.push_back(grid[g]);
      p.slice.push_back(grid[g] == r.best.latency ? r.at_best.objective : evaluate.J(q));
    }
    const InBand profile = ValuesInBand(p.values, p.objective, r.best.latency, threshold);
    const InBand slice = ValuesInBand(p.slice_values, p.slice, r.best.latency, threshold);
    p.identified_min = profile.min;
    p.identified_max = profile.max;
    const FitBound searched{static_cast<double>(grid.front()), static_cast<double>(grid.back())};
    p.verdict = RangeVerdict(profile.min, profile.max, searched, effect.prior, profile.all);
    p.slice_verdict = RangeVerdict(slice.min, slice.max, searched, effect.prior, slice.all);
    r.profiles.push_back(std::move(p));
  }
  Say(options, "identify: profiles done");

  // 8. The evidence set: the fit, every other basin, and the arm at each end of every
  //    identified range (the profile's re-optimised point at its outermost value inside).
  auto add = [&](const std::string& label, const FitPoint& point, double value) {
    for (const EvidenceArm& arm : r.evidence) {
      if (arm.point.latency == point.latency && arm.point.x == point.x) return;
    }
    r.evidence.push_back({label, point, value});
  };
  add("fit", r.best, r.at_best.objective);
  for (size_t b = 0; b < r.basins.size(); ++b) {
    add("basin " + std::to_string(b + 1), r.basins[b].point, r.basins[b].at.objective);
  }
  for (const Profile& p : r.profiles) {
    size_t low = p.values.size();
    size_t high = p.values.size();
    for (size_t i = 0; i < p.values.size(); ++i) {
      if (p.objective[i] > threshold) continue;
      if (low == p.values.size()) low = i;
      high = i;
    }
    if (low == p.values.size()) continue;
    add(p.key + " at its lowest", p.argmin[low], p.objective[low]);
    add(p.key + " at its highest", p.argmin[high], p.objective[high]);
  }
  r.evaluations = evaluate.count();
  Say(options, "identify: " + std::to_string(r.evaluations) + " simulations for the fit, " +
                   "basins and profiles");
  return r;
}

FitResult FitRealArm(const std::filesystem::path& scenario_file, const FitNumbers& target,
                     const FitBounds& bounds, const FitOptions& options) {
  const Evaluator evaluator(scenario_file, target);
  FitResult r =
      FitObjective([&](const FitPoint& p) { return evaluator(p); }, target, bounds, options);
  r.readings = evaluator.Readings(r.best, kSettlingReadings);
  r.evaluations += 1;
  return r;
}

std::vector<ReadingEvaluation> EvaluateReadings(const std::filesystem::path& scenario_file,
                                                const FitNumbers& target, const FitPoint& point) {
  return Evaluator(scenario_file, target).Readings(point, kSettlingReadings);
}

}  // namespace eodbench
