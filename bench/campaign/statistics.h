#ifndef EODBENCH_BENCH_CAMPAIGN_STATISTICS_H_
#define EODBENCH_BENCH_CAMPAIGN_STATISTICS_H_

#include <cstddef>
#include <span>
#include <vector>

namespace eodbench {

// The summary statistics of a campaign (campaigns/README.md), for a metric where lower is
// better. Pure functions, checked against hand-computed values in tests/bench.

struct Distributional {
  std::size_t n = 0;
  double mean = 0.0;
  double std = 0.0;     // sample standard deviation (n - 1); 0 for n = 1
  double median = 0.0;  // quantile 0.5
  double p5 = 0.0;      // quantile 0.05
  double p95 = 0.0;     // quantile 0.95
  double worst = 0.0;   // the largest value
  double cvar95 = 0.0;  // mean of the worst ceil(0.05 n) values (the largest ones)
};

// Quantile p in [0, 1] of sorted values, by linear interpolation between order statistics
// (Hyndman and Fan's type 7, numpy's default): h = (n - 1) p, x[floor h] + (h - floor h)
// (x[floor h + 1] - x[floor h]). `sorted` is non-empty and sorted (EODBENCH_DEMAND).
double Quantile(std::span<const double> sorted, double p);

// The statistics of `values` (any order; copied and sorted inside). n = 0: all zero.
Distributional Describe(std::span<const double> values);

// A share k / n with its 95 % Wilson score interval (z = 1.959964). n = 0: share 0, [0, 1].
struct Share {
  double n = 0.0;  // trials (ties count as half a win, so k may be fractional)
  double k = 0.0;
  double share = 0.0;
  double low = 0.0;
  double high = 1.0;
};
Share WilsonShare(double k, double n);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_STATISTICS_H_
