#include "bench/campaign/statistics.h"

#include <algorithm>
#include <cmath>

#include "bench/io/demand.h"

namespace eodbench {

double Quantile(std::span<const double> sorted, double p) {
  EODBENCH_DEMAND(!sorted.empty(), "Quantile of no values");
  EODBENCH_DEMAND(std::is_sorted(sorted.begin(), sorted.end()), "Quantile of unsorted values");
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

Distributional Describe(std::span<const double> values) {
  Distributional d;
  d.n = values.size();
  if (d.n == 0) return d;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (double v : sorted) sum += v;
  d.mean = sum / static_cast<double>(d.n);
  if (d.n > 1) {
    double squares = 0.0;
    for (double v : sorted) squares += (v - d.mean) * (v - d.mean);
    d.std = std::sqrt(squares / static_cast<double>(d.n - 1));
  }
  d.median = Quantile(sorted, 0.5);
  d.p5 = Quantile(sorted, 0.05);
  d.p95 = Quantile(sorted, 0.95);
  d.worst = sorted.back();
  // ceil(0.05 n) without floating point: (n + 19) / 20.
  const std::size_t tail = (d.n + 19) / 20;
  double tail_sum = 0.0;
  for (std::size_t k = d.n - tail; k < d.n; ++k) tail_sum += sorted[k];
  d.cvar95 = tail_sum / static_cast<double>(tail);
  return d;
}

Share WilsonShare(double k, double n) {
  Share s;
  s.n = n;
  s.k = k;
  if (!(n > 0.0)) return s;
  constexpr double z = 1.959963984540054;
  const double p = k / n;
  const double z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n)) / (1.0 + z2n);
  s.share = p;
  // At k = 0 (k = n) the lower (upper) end is exactly 0 (1); rounding would leave 1e-17.
  s.low = k <= 0.0 ? 0.0 : std::max(0.0, centre - half);
  s.high = k >= n ? 1.0 : std::min(1.0, centre + half);
  return s;
}

}  // namespace eodbench
