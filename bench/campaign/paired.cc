#include "bench/campaign/paired.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "bench/campaign/statistics.h"
#include "bench/io/counter_random.h"

namespace eodbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kZ975 = 1.959963984540054;  // Φ⁻¹(0.975)
constexpr double kZ80 = 0.8416212335729143;  // Φ⁻¹(0.8)
constexpr std::size_t kExactLimit = 50;      // scipy's "auto": exact up to 50 differences

// Ranks 1 … n of `values`, ties given the mean of their ranks (scipy.stats.rankdata's
// "average"), and Σ t(t² − 1) over the groups of t tied values.
struct Ranks {
  std::vector<double> rank;
  double tie_term = 0.0;
};
Ranks AverageRanks(const std::vector<double>& values) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return values[x] < values[y]; });
  Ranks r;
  r.rank.assign(n, 0.0);
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start + 1;
    while (end < n && values[order[end]] == values[order[start]]) ++end;
    const double mean_rank = 0.5 * static_cast<double>(start + 1 + end);  // ranks start+1 … end
    for (std::size_t k = start; k < end; ++k) r.rank[order[k]] = mean_rank;
    const double t = static_cast<double>(end - start);
    r.tie_term += t * (t * t - 1.0);
    start = end;
  }
  return r;
}

// P(R+ = r), r = 0 … n(n+1)/2, built as scipy's _get_wilcoxon_distr builds it (the same sums in
// the same order): adding rank k halves each term and shifts a copy by k.
std::vector<double> SignedRankDistribution(std::size_t n) {
  std::vector<double> c(1, 1.0);
  for (std::size_t k = 1; k <= n; ++k) {
    std::vector<double> next(k * (k + 1) / 2 + 1, 0.0);
    const std::size_t m = c.size();
    for (std::size_t i = 0; i < m; ++i) next[i] = c[i] * 0.5;
    for (std::size_t i = 0; i < m; ++i) next[next.size() - m + i] += c[i] * 0.5;
    c = std::move(next);
  }
  return c;
}

double ExactTwoSided(std::size_t n, double r_plus) {
  const std::vector<double> pmf = SignedRankDistribution(n);
  const std::size_t r = static_cast<std::size_t>(r_plus);
  if (r == (pmf.size() - 1) / 2) return 1.0;  // the centre
  double less = 0.0, greater = 0.0;
  for (std::size_t i = 0; i <= r; ++i) less += pmf[i];
  for (std::size_t i = r; i < pmf.size(); ++i) greater += pmf[i];
  return std::clamp(2.0 * std::min(less, greater), 0.0, 1.0);
}

}  // namespace

Wilcoxon WilcoxonSignedRank(std::span<const double> d) {
  std::vector<double> magnitude;
  std::vector<int> sign;
  for (const double v : d) {
    if (v == 0.0) continue;
    magnitude.push_back(std::fabs(v));
    sign.push_back(v > 0.0 ? 1 : -1);
  }
  Wilcoxon w;
  w.n = magnitude.size();
  if (w.n == 0) {
    w.p = kNaN;
    return w;
  }
  const Ranks ranks = AverageRanks(magnitude);
  for (std::size_t k = 0; k < w.n; ++k) (sign[k] > 0 ? w.r_plus : w.r_minus) += ranks.rank[k];
  const bool zeros = w.n < d.size();
  w.exact = d.size() <= kExactLimit && !zeros && ranks.tie_term == 0.0;
  if (w.exact) {
    w.p = ExactTwoSided(w.n, w.r_plus);
    return w;
  }
  const double n = static_cast<double>(w.n);
  const double mean = n * (n + 1.0) * 0.25;
  const double sd = std::sqrt((n * (n + 1.0) * (2.0 * n + 1.0) - 0.5 * ranks.tie_term) / 24.0);
  const double z = (std::min(w.r_plus, w.r_minus) - mean) / sd;
  w.p = std::erfc(std::fabs(z) / std::sqrt(2.0));  // 2 (1 − Φ(|z|))
  return w;
}

double SignTestP(long long k, long long n) {
  if (n <= 0) return kNaN;
  const long long tail = std::min(k, n - k);
  if (2 * tail == n) return 1.0;
  // P(X ≤ tail) summed from the largest term down: the first from logs, so that large n cannot
  // underflow the binomial coefficient, each next by C(n, i − 1) = C(n, i) i / (n − i + 1);
  // terms below 1e-17 of the sum change nothing.
  const double dn = static_cast<double>(n), dt = static_cast<double>(tail);
  double term = std::exp(std::lgamma(dn + 1.0) - std::lgamma(dt + 1.0) -
                         std::lgamma(dn - dt + 1.0) - dn * std::log(2.0));
  double sum = 0.0;
  for (long long i = tail; i >= 0 && term >= sum * 1e-17; --i) {
    sum += term;
    term *= static_cast<double>(i) / (dn - static_cast<double>(i) + 1.0);
  }
  return std::min(1.0, 2.0 * sum);
}

std::vector<double> HolmAdjust(std::span<const double> p) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!std::isnan(p[k])) order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return p[x] < p[y]; });
  std::vector<double> adjusted(p.size(), kNaN);
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t j = 0; j < order.size(); ++j) {
    running = std::max(running, (m - static_cast<double>(j)) * p[order[j]]);
    adjusted[order[j]] = std::min(1.0, running);
  }
  return adjusted;
}

double PairsForPower(double dz) {
  if (std::isnan(dz) || dz == 0.0 || std::isinf(dz)) return kNaN;
  const double ratio = (kZ975 + kZ80) / dz;
  return std::max(2.0, std::ceil(ratio * ratio + kZ975 * kZ975 / 2.0));
}

Interval BootstrapMeanInterval(std::span<const double> d, std::uint64_t seed, int resamples) {
  if (d.empty() || resamples <= 0) return {kNaN, kNaN};
  const std::uint64_t n = d.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  UniformPair u;
  for (std::uint64_t b = 0; b < static_cast<std::uint64_t>(resamples); ++b) {
    double sum = 0.0;
    for (std::uint64_t i = 0; i < n; ++i) {
      const std::uint64_t t = b * n + i;
      if (t % 2 == 0) u = CounterUniforms(seed, t / 2, "paired-bootstrap");
      const double x = t % 2 == 0 ? u.u1 : u.u2;
      sum += d[std::min(n - 1, static_cast<std::uint64_t>(x * static_cast<double>(n)))];
    }
    means[b] = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {Quantile(means, 0.025), Quantile(means, 0.975)};
}

PairedStatistics DescribePaired(std::span<const double> d, const BootstrapSettings& settings) {
  PairedStatistics s;
  s.n = d.size();
  s.wilcoxon = WilcoxonSignedRank(d);
  for (const double v : d) (v > 0.0 ? s.positive : v < 0.0 ? s.negative : s.zeros) += 1;
  s.sign_p = SignTestP(s.positive, s.positive + s.negative);
  const double ranks = s.wilcoxon.r_plus + s.wilcoxon.r_minus;
  s.rank_biserial = ranks > 0.0 ? (s.wilcoxon.r_plus - s.wilcoxon.r_minus) / ranks : kNaN;
  if (s.n == 0) {
    s.mean = s.cohen_dz = s.pairs_for_power = kNaN;
    s.interval = {kNaN, kNaN};
    return s;
  }
  const Distributional described = Describe(d);
  s.mean = described.mean;
  s.cohen_dz = s.n > 1 && described.std > 0.0 ? described.mean / described.std : kNaN;
  s.pairs_for_power = PairsForPower(s.cohen_dz);
  s.interval = BootstrapMeanInterval(d, settings.seed, settings.resamples);
  return s;
}

}  // namespace eodbench
