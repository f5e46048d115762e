#include "bench/tuning/nelder_mead.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "bench/io/format.h"

namespace eodbench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Point = std::vector<double>;  // scaled coordinates, each in [0, 1]

// splitmix64: tiny, well mixed, and the same numbers on every standard library.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  double Uniform() {  // [0, 1)
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  double Gaussian() {                   // Box-Muller
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  uint64_t state_;
};

struct Vertex {
  Point y;
  double f;
};

class Search {
 public:
  Search(const std::function<double(std::span<const double>)>& objective,
         std::span<const SearchDimension> box, const NelderMeadOptions& options)
      : objective_(objective),
        box_(box),
        options_(options),
        random_(options.seed),
        x_(box.size()) {}

  bool Exhausted() const { return result_.evaluations >= options_.budget; }

  // Evaluates at the projection of y onto the box (y is projected in place).
  double Evaluate(Point& y) {
    for (size_t j = 0; j < y.size(); ++j) {
      y[j] = std::clamp(y[j], 0.0, 1.0);
      x_[j] = ToBox(j, y[j]);
    }
    double f = objective_(std::span<const double>(x_));
    if (!std::isfinite(f)) f = kInf;
    const int index = result_.evaluations++;
    if (index == 0 || f < result_.value) {
      result_.value = f;
      result_.x = x_;
      best_y_ = y;
    }
    result_.best_so_far.push_back(result_.value);
    if (options_.on_evaluation) options_.on_evaluation(index, x_, f);
    return f;
  }

  NelderMeadResult Run(std::span<const double> start) {
    const size_t n = box_.size();
    Point y0(n);
    for (size_t j = 0; j < n; ++j) y0[j] = FromBox(j, start[j]);
    result_.best_so_far.reserve(options_.budget);
    bool first = true;
    while (!Exhausted()) {
      if (!first) {
        ++result_.restarts;
        if (std::isfinite(result_.value)) {
          y0 = best_y_;
        } else {
          for (double& v : y0) v = random_.Uniform();
        }
      }
      first = false;
      RunSimplex(y0);
    }
    return result_;
  }

 private:
  double ToBox(size_t j, double y) const {
    const SearchDimension& d = box_[j];
    if (d.scale == SearchScale::kLog) {
      const double lo = std::log(d.lower), hi = std::log(d.upper);
      return std::clamp(std::exp(lo + y * (hi - lo)), d.lower, d.upper);
    }
    return std::clamp(d.lower + y * (d.upper - d.lower), d.lower, d.upper);
  }
  double FromBox(size_t j, double x) const {
    const SearchDimension& d = box_[j];
    x = std::clamp(x, d.lower, d.upper);
    if (d.upper == d.lower) return 0.0;
    if (d.scale == SearchScale::kLog) {
      return (std::log(x) - std::log(d.lower)) / (std::log(d.upper) - std::log(d.lower));
    }
    return (x - d.lower) / (d.upper - d.lower);
  }

  // One Nelder-Mead run from y0 until the simplex collapses or the budget is spent.
  void RunSimplex(const Point& y0) {
    const size_t n = y0.size();
    std::vector<Vertex> simplex;
    simplex.reserve(n + 1);
    simplex.push_back({y0, 0.0});
    simplex.back().f = Evaluate(simplex.back().y);
    // Edges: the axes reflected by a random Householder mirror, H = I - 2 v v^T.
    Point v(n);
    double norm = 0.0;
    while (norm < 1e-6) {
      norm = 0.0;
      for (double& c : v) {
        c = random_.Gaussian();
        norm += c * c;
      }
      norm = std::sqrt(norm);
    }
    for (double& c : v) c /= norm;
    for (size_t k = 0; k < n && !Exhausted(); ++k) {
      Point y = simplex[0].y;
      for (size_t j = 0; j < n; ++j) {
        const double edge = (j == k ? 1.0 : 0.0) - 2.0 * v[j] * v[k];
        double step = options_.initial_step * edge;
        // Point the edge into the box where it would leave it.
        if (y[j] + step > 1.0 || y[j] + step < 0.0) step = -step;
        y[j] += step;
      }
      simplex.push_back({y, 0.0});
      simplex.back().f = Evaluate(simplex.back().y);
    }
    if (Exhausted()) return;

    Point centroid(n), trial(n), second(n);
    while (!Exhausted()) {
      std::stable_sort(simplex.begin(), simplex.end(),
                       [](const Vertex& a, const Vertex& b) { return a.f < b.f; });
      double size = 0.0;
      for (size_t i = 1; i <= n; ++i) {
        for (size_t j = 0; j < n; ++j) {
          size = std::max(size, std::abs(simplex[i].y[j] - simplex[0].y[j]));
        }
      }
      if (size < options_.restart_size) return;

      std::fill(centroid.begin(), centroid.end(), 0.0);
      for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < n; ++j) centroid[j] += simplex[i].y[j];
      }
      for (double& c : centroid) c /= static_cast<double>(n);
      Vertex& worst = simplex[n];
      auto along = [&](double t, Point& out) {  // centroid + t (centroid - worst)
        for (size_t j = 0; j < n; ++j) out[j] = centroid[j] + t * (centroid[j] - worst.y[j]);
      };

      along(1.0, trial);
      const double fr = Evaluate(trial);
      if (Exhausted()) return;
      if (fr < simplex[0].f) {
        along(2.0, second);
        const double fe = Evaluate(second);
        if (fe < fr) {
          worst = {second, fe};
        } else {
          worst = {trial, fr};
        }
        continue;
      }
      if (fr < simplex[n - 1].f) {
        worst = {trial, fr};
        continue;
      }
      if (Exhausted()) return;
      const bool outside = fr < worst.f;
      along(outside ? 0.5 : -0.5, second);
      const double fc = Evaluate(second);
      if (outside ? fc <= fr : fc < worst.f) {
        worst = {second, fc};
        continue;
      }
      // Shrink towards the best vertex.
      for (size_t i = 1; i <= n && !Exhausted(); ++i) {
        for (size_t j = 0; j < n; ++j) {
          simplex[i].y[j] = simplex[0].y[j] + 0.5 * (simplex[i].y[j] - simplex[0].y[j]);
        }
        simplex[i].f = Evaluate(simplex[i].y);
      }
    }
  }

  const std::function<double(std::span<const double>)>& objective_;
  std::span<const SearchDimension> box_;
  const NelderMeadOptions& options_;
  Random random_;
  Point x_;       // scratch: the point in box coordinates
  Point best_y_;  // scaled coordinates of result_.x
  NelderMeadResult result_;
};

void Check(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("nelder-mead: " + message);
}

}  // namespace

NelderMeadResult MinimizeNelderMead(const std::function<double(std::span<const double>)>& objective,
                                    std::span<const double> start,
                                    std::span<const SearchDimension> box,
                                    const NelderMeadOptions& options) {
  Check(static_cast<bool>(objective), "no objective");
  Check(!box.empty(), "the box has no dimensions");
  Check(start.size() == box.size(), "start has " + std::to_string(start.size()) +
                                        " coordinates, the box " + std::to_string(box.size()));
  for (size_t j = 0; j < box.size(); ++j) {
    const SearchDimension& d = box[j];
    const std::string where = "dimension " + std::to_string(j) + ": ";
    Check(std::isfinite(d.lower) && std::isfinite(d.upper), where + "bounds must be finite");
    Check(d.lower <= d.upper,
          where + "lower " + FormatExact(d.lower) + " > upper " + FormatExact(d.upper));
    Check(d.scale != SearchScale::kLog || d.lower > 0.0,
          where + "log scale needs lower > 0, got " + FormatExact(d.lower));
    Check(std::isfinite(start[j]), where + "start is not finite");
  }
  Check(options.budget >= 1, "budget must be >= 1, got " + std::to_string(options.budget));
  Check(options.initial_step > 0.0 && options.initial_step <= 1.0,
        "initial_step must be in (0, 1], got " + FormatExact(options.initial_step));
  Check(options.restart_size > 0.0 && options.restart_size < options.initial_step,
        "restart_size must be in (0, initial_step), got " + FormatExact(options.restart_size));
  Search search(objective, box, options);
  return search.Run(start);
}

}  // namespace eodbench
