// The tuner's minimizer on functions whose minimum is known.

#include "bench/tuning/nelder_mead.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace eodbench {
namespace {

double Rosenbrock(std::span<const double> x) {
  double f = 0.0;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    f += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
  }
  return f;
}

std::vector<SearchDimension> Box(size_t n, double lower, double upper,
                                 SearchScale scale = SearchScale::kLinear) {
  return std::vector<SearchDimension>(n, SearchDimension{lower, upper, scale});
}

// 2-D and 3-D Rosenbrock have a single minimum, at (1, ..., 1); every seed must find it.
// (From 4-D on there is a second, local one, which Nelder-Mead may rightly end in.)
TEST(NelderMeadTest, FindsTheRosenbrockMinimumForEverySeed) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    for (size_t n : {2u, 3u}) {
      NelderMeadOptions options;
      options.budget = n == 2 ? 1500 : 4000;
      options.seed = seed;
      const std::vector<double> start =
          n == 2 ? std::vector<double>{-1.2, 1.0} : std::vector<double>{-1.0, 0.5, -0.5};
      const auto box = Box(n, -2.0, 2.0);
      const NelderMeadResult r = MinimizeNelderMead(Rosenbrock, start, box, options);
      for (double x : r.x) EXPECT_NEAR(x, 1.0, 1e-5) << "seed " << seed << ", n " << n;
      EXPECT_LT(r.value, 1e-10) << "seed " << seed << ", n " << n;
    }
  }
}

TEST(NelderMeadTest, FindsAnInteriorQuadraticMinimum) {
  const std::vector<double> center = {0.3, -1.7, 2.2, 0.05, 4.0};
  auto f = [&](std::span<const double> x) {
    double s = 0.0;
    for (size_t i = 0; i < x.size(); ++i) s += (i + 1.0) * std::pow(x[i] - center[i], 2);
    return s + 7.0;
  };
  NelderMeadOptions options;
  options.budget = 3000;
  const std::vector<double> start(5, 0.0);
  const auto box = Box(5, -5.0, 5.0);
  const NelderMeadResult r = MinimizeNelderMead(f, start, box, options);
  for (size_t i = 0; i < center.size(); ++i) EXPECT_NEAR(r.x[i], center[i], 1e-5) << i;
  EXPECT_NEAR(r.value, 7.0, 1e-9);
}

TEST(NelderMeadTest, StopsAtTheBoxWhenTheMinimumIsOutside) {
  auto f = [](std::span<const double> x) {
    return std::pow(x[0] - 3.0, 2) + std::pow(x[1] + 4.0, 2) + std::pow(x[2] - 0.5, 2);
  };
  NelderMeadOptions options;
  options.budget = 600;
  const std::vector<double> start = {0.0, 0.0, 0.0};
  const auto box = Box(3, -1.0, 1.0);
  std::vector<std::vector<double>> seen;
  options.on_evaluation = [&](int, std::span<const double> x, double) {
    seen.emplace_back(x.begin(), x.end());
  };
  const NelderMeadResult r = MinimizeNelderMead(f, start, box, options);
  EXPECT_NEAR(r.x[0], 1.0, 1e-9);
  EXPECT_NEAR(r.x[1], -1.0, 1e-9);
  EXPECT_NEAR(r.x[2], 0.5, 1e-5);
  for (const auto& x : seen) {
    for (double c : x) {
      ASSERT_GE(c, -1.0);
      ASSERT_LE(c, 1.0);
    }
  }
}

TEST(NelderMeadTest, SpendsExactlyTheBudgetAndReportsTheBestSoFar) {
  for (int budget : {1, 2, 3, 17, 250}) {
    int calls = 0;
    auto f = [&](std::span<const double> x) {
      ++calls;
      return Rosenbrock(x);
    };
    NelderMeadOptions options;
    options.budget = budget;
    const std::vector<double> start = {-1.2, 1.0};
    const auto box = Box(2, -2.0, 2.0);
    const NelderMeadResult r = MinimizeNelderMead(f, start, box, options);
    EXPECT_EQ(calls, budget);
    EXPECT_EQ(r.evaluations, budget);
    ASSERT_EQ(r.best_so_far.size(), static_cast<size_t>(budget));
    EXPECT_EQ(r.best_so_far.front(), Rosenbrock(start));  // the start comes first
    for (size_t k = 1; k < r.best_so_far.size(); ++k) {
      EXPECT_LE(r.best_so_far[k], r.best_so_far[k - 1]);
    }
    EXPECT_EQ(r.best_so_far.back(), r.value);
  }
}

TEST(NelderMeadTest, RestartsOnceTheSimplexCollapsesAndKeepsSpending) {
  // A quadratic converges long before a budget of 2000: the rest goes into restarts.
  auto f = [](std::span<const double> x) { return x[0] * x[0] + x[1] * x[1]; };
  NelderMeadOptions options;
  options.budget = 2000;
  const std::vector<double> start = {0.7, -0.4};
  const auto box = Box(2, -1.0, 1.0);
  const NelderMeadResult r = MinimizeNelderMead(f, start, box, options);
  EXPECT_GT(r.restarts, 0);
  EXPECT_EQ(r.evaluations, 2000);
  EXPECT_LT(r.value, 1e-12);
}

std::vector<std::vector<double>> Trajectory(uint64_t seed, NelderMeadResult* result) {
  std::vector<std::vector<double>> points;
  NelderMeadOptions options;
  options.budget = 400;
  options.seed = seed;
  options.on_evaluation = [&](int, std::span<const double> x, double) {
    points.emplace_back(x.begin(), x.end());
  };
  const std::vector<double> start = {-1.2, 1.0, 0.3};
  const auto box = Box(3, -2.0, 2.0);
  *result = MinimizeNelderMead(Rosenbrock, start, box, options);
  return points;
}

TEST(NelderMeadTest, IsBitForBitDeterministicForASeed) {
  NelderMeadResult a, b, c;
  const auto pa = Trajectory(42, &a);
  const auto pb = Trajectory(42, &b);
  const auto pc = Trajectory(43, &c);
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t k = 0; k < pa.size(); ++k) {
    ASSERT_EQ(std::memcmp(pa[k].data(), pb[k].data(), sizeof(double) * pa[k].size()), 0) << k;
  }
  EXPECT_EQ(std::memcmp(&a.value, &b.value, sizeof(double)), 0);
  EXPECT_EQ(a.x, b.x);
  // Another seed orients the simplex differently: same start, then other points.
  EXPECT_EQ(pa[0], pc[0]);
  EXPECT_NE(pa[1], pc[1]);
}

TEST(NelderMeadTest, TreatsNonFiniteValuesAsWorstAndStillFindsTheMinimum) {
  // NaN on half the box, +inf on a strip: the minimum at (-0.5, 0.2) is elsewhere.
  auto f = [](std::span<const double> x) {
    if (x[0] > 0.25) return std::numeric_limits<double>::quiet_NaN();
    if (x[1] > 0.8) return std::numeric_limits<double>::infinity();
    return std::pow(x[0] + 0.5, 2) + std::pow(x[1] - 0.2, 2);
  };
  NelderMeadOptions options;
  options.budget = 800;
  const std::vector<double> start = {0.9, 0.9};  // starts where the value is NaN
  const auto box = Box(2, -1.0, 1.0);
  const NelderMeadResult r = MinimizeNelderMead(f, start, box, options);
  EXPECT_NEAR(r.x[0], -0.5, 1e-5);
  EXPECT_NEAR(r.x[1], 0.2, 1e-5);
}

TEST(NelderMeadTest, SurvivesAnObjectiveThatIsNeverFinite) {
  auto f = [](std::span<const double>) { return std::numeric_limits<double>::quiet_NaN(); };
  NelderMeadOptions options;
  options.budget = 300;
  const std::vector<double> start = {0.0, 0.0};
  const auto box = Box(2, -1.0, 1.0);
  const NelderMeadResult r = MinimizeNelderMead(f, start, box, options);
  EXPECT_EQ(r.evaluations, 300);
  EXPECT_EQ(r.value, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.x, start);
}

TEST(NelderMeadTest, SearchesLogScaledGainsOverDecades) {
  // Minimum at x = 250 in [1e-3, 1e5]; the y coordinate is linear.
  auto f = [](std::span<const double> x) {
    return std::pow(std::log10(x[0] / 250.0), 2) + std::pow(x[1] - 0.5, 2);
  };
  NelderMeadOptions options;
  options.budget = 500;
  const std::vector<double> start = {1.0, 0.0};
  const std::vector<SearchDimension> box = {{1e-3, 1e5, SearchScale::kLog}, {-1.0, 1.0}};
  const NelderMeadResult r = MinimizeNelderMead(f, start, box, options);
  EXPECT_NEAR(r.x[0] / 250.0, 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 0.5, 1e-5);
}

TEST(NelderMeadTest, ProjectsAStartOutsideTheBox) {
  std::vector<double> first;
  NelderMeadOptions options;
  options.budget = 5;
  options.on_evaluation = [&](int index, std::span<const double> x, double) {
    if (index == 0) first.assign(x.begin(), x.end());
  };
  const std::vector<double> start = {-10.0, 0.5, 10.0};
  const auto box = Box(3, -1.0, 1.0);
  MinimizeNelderMead(Rosenbrock, start, box, options);
  EXPECT_EQ(first, (std::vector<double>{-1.0, 0.5, 1.0}));
}

TEST(NelderMeadTest, RejectsBadInput) {
  const std::vector<double> start = {0.0, 0.0};
  const auto box = Box(2, -1.0, 1.0);
  NelderMeadOptions options;
  const std::vector<double> short_start = {0.0};
  EXPECT_THROW(MinimizeNelderMead(Rosenbrock, short_start, box, options), std::invalid_argument);
  const std::vector<SearchDimension> inverted = {{1.0, -1.0}, {-1.0, 1.0}};
  EXPECT_THROW(MinimizeNelderMead(Rosenbrock, start, inverted, options), std::invalid_argument);
  const std::vector<SearchDimension> bad_log = {{0.0, 1.0, SearchScale::kLog}, {-1.0, 1.0}};
  EXPECT_THROW(MinimizeNelderMead(Rosenbrock, start, bad_log, options), std::invalid_argument);
  const std::vector<double> nan_start = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  EXPECT_THROW(MinimizeNelderMead(Rosenbrock, nan_start, box, options), std::invalid_argument);
  NelderMeadOptions no_budget;
  no_budget.budget = 0;
  EXPECT_THROW(MinimizeNelderMead(Rosenbrock, start, box, no_budget), std::invalid_argument);
  NelderMeadOptions bad_step;
  bad_step.initial_step = 0.0;
  EXPECT_THROW(MinimizeNelderMead(Rosenbrock, start, box, bad_step), std::invalid_argument);
}

}  // namespace
}  // namespace eodbench
