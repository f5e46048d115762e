#ifndef EODBENCH_BENCH_CAMPAIGN_PAIRED_H_
#define EODBENCH_BENCH_CAMPAIGN_PAIRED_H_

// Paired statistics of two controllers on the same samples: for differences d_i = a_i − b_i
// (a metric where lower is better, so d < 0 favours a), what a campaign summary and
// `eodbench compare` say about them (campaigns/README.md, "The statistics", defines each figure).
// Pure functions: no I/O, no MuJoCo. Every p-value is checked against scipy 1.10 (Debian 12)
// in tests/bench/campaign/paired_scipy_test.py; a figure that is undefined (no samples, a
// standard deviation of 0) is NaN.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace eodbench {

// The Wilcoxon signed-rank test of "the differences are symmetric about 0", two-sided, with
// zeros dropped (scipy's zero_method="wilcox") and ranks of |d| averaged over ties:
//   - exact (the distribution of R+ over the 2^n sign patterns) when the non-zero differences
//     number at most 50 with no zero and no tie among |d|: scipy.stats.wilcoxon's default;
//   - otherwise the normal approximation z = (min(R+, R−) − n(n+1)/4) / σ with the tie
//     correction σ² = [n(n+1)(2n+1) − ½ Σ t(t² − 1)] / 24 over groups of t tied ranks, and no
//     continuity correction (scipy's default correction=False); p = 2 (1 − Φ(|z|)).
// scipy 1.10's default differs in one case: with n ≤ 50, no zero but tied |d|, it still uses
// the exact table, on the integer part of R+; this uses the normal approximation there, which
// is what scipy's method="approx" gives (and newer scipy's default). NaN if every d is 0.
struct Wilcoxon {
  std::size_t n = 0;     // the non-zero differences
  double r_plus = 0.0;   // the sum of the ranks of the positive differences
  double r_minus = 0.0;  // of the negative ones
  bool exact = false;
  double p = 0.0;
};
Wilcoxon WilcoxonSignedRank(std::span<const double> d);

// The exact sign test, two-sided: P(a Binomial(n, ½) count is at least as far from n/2 as k),
// = min(1, 2 P(X ≤ min(k, n − k))), scipy.stats.binomtest(k, n, 0.5).pvalue. NaN for n = 0.
double SignTestP(long long k, long long n);

// Holm–Bonferroni adjusted p-values, in the order given: with the m defined p sorted
// p(1) ≤ … ≤ p(m), adj(i) = min(1, max over j ≤ i of (m − j + 1) p(j)) (statsmodels'
// multipletests(method="holm")). NaN entries stay NaN and are not counted in m.
std::vector<double> HolmAdjust(std::span<const double> p);

// The pairs a two-sided paired t-test at α = 0.05 needs for 80 % power at effect size d_z:
// n = ⌈((z₀.₉₇₅ + z₀.₈) / d_z)² + z₀.₉₇₅² / 2⌉, the normal approximation with Guenther's (1981)
// small-sample term for the t-test, at least 2. NaN for d_z = 0 or NaN.
double PairsForPower(double dz);

// The percentile bootstrap of the mean of d: `resamples` resamples of n drawn with
// replacement, their means, and the type-7 quantiles 0.025 and 0.975 of those. Draw t of the
// flat sequence (resample b, position i: t = b n + i) picks d[floor(n u)], u the first
// (t even) or second (t odd) uniform of CounterUniforms(seed, t / 2, "paired-bootstrap")
// (bench/io/counter_random.h): a pure function of (d, seed, resamples). n = 0: NaN.
struct Interval {
  double low = 0.0;
  double high = 0.0;
};
inline constexpr int kBootstrapResamples = 10000;
Interval BootstrapMeanInterval(std::span<const double> d, std::uint64_t seed,
                               int resamples = kBootstrapResamples);

struct BootstrapSettings {
  std::uint64_t seed = 0;
  int resamples = kBootstrapResamples;
};

// Everything above on one sample of differences.
struct PairedStatistics {
  std::size_t n = 0;
  double mean = 0.0;  // mean of d
  Interval interval;  // its bootstrap 95 % interval
  Wilcoxon wilcoxon;
  long long positive = 0;  // d > 0: b better
  long long negative = 0;  // d < 0: a better
  long long zeros = 0;
  double sign_p = 0.0;  // SignTestP(positive, positive + negative)
  // Cohen's d_z = mean(d) / sd(d), sd with n − 1: the mean difference in standard deviations
  // of the differences.
  double cohen_dz = 0.0;
  // The matched-pairs rank-biserial correlation (R+ − R−) / (R+ + R−), in [−1, 1]: +1 when
  // every non-zero d is positive (a worse on every sample), −1 when a is better on all.
  double rank_biserial = 0.0;
  double pairs_for_power = 0.0;  // PairsForPower(cohen_dz)
};
PairedStatistics DescribePaired(std::span<const double> d, const BootstrapSettings& settings);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_PAIRED_H_
