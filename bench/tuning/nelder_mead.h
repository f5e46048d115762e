#ifndef EODBENCH_BENCH_TUNING_NELDER_MEAD_H_
#define EODBENCH_BENCH_TUNING_NELDER_MEAD_H_

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace eodbench {

// How one coordinate of the search box is explored: evenly, or evenly in its logarithm
// (for gains that may span decades; needs 0 < lower).
enum class SearchScale { kLinear, kLog };

// One coordinate of the search box, [lower, upper] inclusive.
struct SearchDimension {
  double lower = 0.0;
  double upper = 1.0;
  SearchScale scale = SearchScale::kLinear;
};

struct NelderMeadOptions {
  int budget = 200;            // objective evaluations; exactly this many are made
  uint64_t seed = 1;           // orientation of every simplex, and restart points
  double initial_step = 0.2;   // simplex edge, as a fraction of each (scaled) box side
  double restart_size = 1e-7;  // restart once the simplex is this small (same units)
  // called after every evaluation with its 0-based index, the point and the value (+inf
  // for a non-finite objective); optional, e.g. for `eodbench tune` to print progress.
  std::function<void(int index, std::span<const double> x, double value)> on_evaluation;
};

struct NelderMeadResult {
  std::vector<double> x;            // the best point evaluated
  double value = 0.0;               // its objective value (+inf if none was finite)
  int evaluations = 0;              // == options.budget
  int restarts = 0;                 // simplices started after the first one
  std::vector<double> best_so_far;  // best value after each evaluation
};

// Minimizes `objective` over the box by Nelder-Mead (reflection 1, expansion 2,
// contraction 1/2, shrink 1/2), deterministically for a given seed.
//
// - Works in coordinates scaled to [0, 1]^n (log scale where asked); every trial point is
//   projected onto the box before it is evaluated, so the objective never sees a point
//   outside it.
// - The first point evaluated is `start` (projected onto the box). The first simplex is
//   `start` plus n edges of length initial_step along a random orthonormal frame (a
//   Householder reflection of the axes by a seeded random direction).
// - When the simplex has shrunk below restart_size, a new one of the initial size is
//   started around the best point so far (from a random point if no value was finite yet),
//   until the budget is spent. So the budget is fixed and equal for every caller.
// - A NaN or infinite objective value counts as +inf (a diverged simulation is just bad).
// - Randomness comes from a built-in splitmix64 generator, identical on every platform.
//
// @throws std::invalid_argument if start.size() != box.size(), a dimension has non-finite
// bounds, lower > upper, a log-scale lower <= 0, start is not finite, budget < 1,
// initial_step is not in (0, 1], or restart_size is not in (0, initial_step).
NelderMeadResult MinimizeNelderMead(const std::function<double(std::span<const double>)>& objective,
                                    std::span<const double> start,
                                    std::span<const SearchDimension> box,
                                    const NelderMeadOptions& options);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_TUNING_NELDER_MEAD_H_
