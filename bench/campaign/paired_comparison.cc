#include "bench/campaign/paired_comparison.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/io/demand.h"
#include "bench/io/format.h"

namespace eodbench {
namespace {

using nlohmann::json;

// A figure, or null when it is undefined (NaN).
json Number(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

std::string MetricLabel(const ComparedMetric& m) {
  const std::string name(MetricInfoOf(m.metric).name);
  return m.score ? "score (" + name + ")" : name;
}

// Three significant digits; "—" when undefined.
std::string S(double v) { return std::isnan(v) ? "—" : FormatSignificant(v, 3); }

constexpr double kAlpha = 0.05;  // the level a sentence calls significant

std::string Possessive(const std::string& label) { return label + "'s"; }

}  // namespace

std::vector<ComparedMetric> SummaryComparedMetrics(Metric score) {
  std::vector<ComparedMetric> metrics = {{score, true}};
  for (const Metric m : {Metric::kIae, Metric::kRmse, Metric::kSteadyRmse, Metric::kLimitCycle}) {
    if (m != score) metrics.push_back({m, false});
  }
  return metrics;
}

std::vector<PairedComparison> CompareControllers(
    const std::vector<std::vector<std::vector<double>>>& values,
    std::span<const ComparedMetric> metrics, const BootstrapSettings& settings) {
  std::vector<PairedComparison> pairs;
  for (std::size_t a = 0; a < values.size(); ++a) {
    for (std::size_t b = a + 1; b < values.size(); ++b) {
      PairedComparison pair{a, b, {}};
      for (std::size_t m = 0; m < metrics.size(); ++m) {
        const std::vector<double>& x = values[a][m];
        const std::vector<double>& y = values[b][m];
        EODBENCH_DEMAND(x.size() == y.size(), "paired values of unequal length");
        std::vector<double> d;
        for (std::size_t i = 0; i < x.size(); ++i) {
          if (!std::isnan(x[i]) && !std::isnan(y[i])) d.push_back(x[i] - y[i]);
        }
        pair.blocks.push_back({metrics[m], DescribePaired(d, settings), 0.0, 0.0});
      }
      pairs.push_back(std::move(pair));
    }
  }
  // The family: every pair × metric of the scenario, for each test.
  std::vector<double> wilcoxon, sign;
  for (const PairedComparison& p : pairs) {
    for (const PairedBlock& block : p.blocks) {
      wilcoxon.push_back(block.stats.wilcoxon.p);
      sign.push_back(block.stats.sign_p);
    }
  }
  const std::vector<double> wilcoxon_holm = HolmAdjust(wilcoxon);
  const std::vector<double> sign_holm = HolmAdjust(sign);
  std::size_t k = 0;
  for (PairedComparison& p : pairs) {
    for (PairedBlock& block : p.blocks) {
      block.wilcoxon_p_holm = wilcoxon_holm[k];
      block.sign_p_holm = sign_holm[k];
      ++k;
    }
  }
  return pairs;
}

json PairedBlockJson(const PairedBlock& block, const std::string& a, const std::string& b) {
  const PairedStatistics& s = block.stats;
  return {{"metric", std::string(MetricKey(block.metric.metric))},
          {"score", block.metric.score},
          {"unit", std::string(MetricInfoOf(block.metric.metric).unit)},
          {"n", s.n},
          {"mean_diff", Number(s.mean)},
          {"ci_low", Number(s.interval.low)},
          {"ci_high", Number(s.interval.high)},
          {"wilcoxon",
           {{"n", s.wilcoxon.n},
            {"r_plus", s.wilcoxon.r_plus},
            {"r_minus", s.wilcoxon.r_minus},
            {"method", s.wilcoxon.n == 0  ? "none"
                       : s.wilcoxon.exact ? "exact"
                                          : "normal"},
            {"p", Number(s.wilcoxon.p)},
            {"p_holm", Number(block.wilcoxon_p_holm)}}},
          {"sign",
           {{"positive", s.positive},
            {"negative", s.negative},
            {"zeros", s.zeros},
            {"p", Number(s.sign_p)},
            {"p_holm", Number(block.sign_p_holm)}}},
          {"cohen_dz", Number(s.cohen_dz)},
          {"rank_biserial", Number(s.rank_biserial)},
          {"pairs_for_80_power", std::isnan(s.pairs_for_power)
                                     ? json(nullptr)
                                     : json(static_cast<long long>(s.pairs_for_power))},
          {"sentence", PairedSentence(block, a, b)}};
}

std::string FormatP(double p) {
  if (std::isnan(p)) return "—";
  if (p >= 0.001) return FormatFixed(p, 3);
  std::ostringstream out;
  out.precision(1);
  out << std::scientific << p;
  return out.str();
}

std::string PairedSentence(const PairedBlock& block, const std::string& a, const std::string& b) {
  const PairedStatistics& s = block.stats;
  const std::string metric = MetricLabel(block.metric);
  if (s.n == 0) {
    return "No sample where both " + a + " and " + b + " finished with a value of " + metric + ".";
  }
  const std::string unit(MetricInfoOf(block.metric.metric).unit);
  const std::string unit_text = unit == "1" ? "" : " " + unit;
  const std::string on = " on " + std::to_string(s.n) + (s.n == 1 ? " sample" : " samples");
  const double holm = block.wilcoxon_p_holm;
  const std::string p = std::isnan(holm) ? ", no test (every difference is 0)"
                                         : ", p = " + FormatP(holm) + " after correction";
  const Interval& ci = s.interval;
  if (ci.high < 0.0 || ci.low > 0.0) {
    const bool a_lower = ci.high < 0.0;
    const std::string& lower = a_lower ? a : b;
    const std::string& higher = a_lower ? b : a;
    const double near = a_lower ? -ci.high : ci.low;
    const double far = a_lower ? -ci.low : ci.high;
    return Possessive(lower) + " " + metric + " is lower than " + Possessive(higher) + " by " +
           S(std::fabs(s.mean)) + unit_text + " (95 % interval " + S(near) + "–" + S(far) + ")" +
           on + p +
           (holm < kAlpha ? "."
                          : ": not significant at " + FormatSignificant(kAlpha, 2) +
                                ", too few samples to be sure.");
  }
  return a + " and " + b + " do not differ clearly in " + metric + ": " + a + " − " + b + " = " +
         S(s.mean) + unit_text + " (95 % interval " + S(ci.low) + " to " + S(ci.high) + ")" + on +
         p + ".";
}

std::string PairedMarkdown(const std::vector<PairedComparison>& pairs,
                           const std::vector<std::string>& labels) {
  std::ostringstream md;
  md << "| A − B | metric | n | mean A − B [95 % interval] | Wilcoxon p (Holm) | sign test p "
        "(Holm) | d_z | rank-biserial | pairs for 80 % power |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const PairedComparison& p : pairs) {
    for (const PairedBlock& block : p.blocks) {
      const PairedStatistics& s = block.stats;
      md << "| " << labels[p.a] << " − " << labels[p.b] << " | " << MetricLabel(block.metric)
         << ", " << MetricInfoOf(block.metric.metric).unit << " | " << s.n << " | " << S(s.mean)
         << " [" << S(s.interval.low) << ", " << S(s.interval.high) << "] | "
         << FormatP(s.wilcoxon.p) << " (" << FormatP(block.wilcoxon_p_holm) << ")"
         << (s.wilcoxon.n > 0 && !s.wilcoxon.exact ? " ≈" : "") << " | " << FormatP(s.sign_p)
         << " (" << FormatP(block.sign_p_holm) << ") | " << S(s.cohen_dz) << " | "
         << S(s.rank_biserial) << " | "
         << (std::isnan(s.pairs_for_power) ? "—" : FormatExact(s.pairs_for_power)) << " |\n";
    }
  }
  md << "\n";
  for (const PairedComparison& p : pairs) {
    for (const PairedBlock& block : p.blocks) {
      md << "- " << PairedSentence(block, labels[p.a], labels[p.b]) << "\n";
    }
  }
  return md.str();
}

}  // namespace eodbench
