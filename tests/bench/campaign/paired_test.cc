// bench/campaign/paired.h and paired_comparison.h on fixed samples: values worked by hand (the
// comment beside each says how), and scipy 1.10's where the sums are long.
// tests/bench/campaign/paired_scipy_test.py checks many more against scipy through the CLI.
#include "bench/campaign/paired.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "bench/campaign/paired_comparison.h"

namespace eodbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(PairedWilcoxon, AllPositiveSmallSampleIsExact) {
  // n = 5, every d > 0: R+ = 15, the largest of 2^5 equally likely sums; p = 2 / 32.
  const Wilcoxon w = WilcoxonSignedRank(std::vector<double>{1, 2, 3, 4, 5});
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.r_plus, 15.0);
  EXPECT_EQ(w.r_minus, 0.0);
  EXPECT_DOUBLE_EQ(w.p, 0.0625);
}

TEST(PairedWilcoxon, ExactTwoSidedMatchesScipy) {
  // R+ = 1 + 3 + 5 + 6 = 15 of 21; P(R+ ≥ 15) = 14 / 64; scipy.stats.wilcoxon: 0.4375.
  const Wilcoxon w = WilcoxonSignedRank(std::vector<double>{1, -2, 3, -4, 5, 6});
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.r_plus, 15.0);
  EXPECT_NEAR(w.p, 0.4375, 1e-15);
}

TEST(PairedWilcoxon, TiesUseTheNormalApproximationWithTheTieCorrection) {
  // |d| = 1, 1, 2, 2, 3: ranks 1.5, 1.5, 3.5, 3.5, 5; R+ = 13.5, R− = 1.5. σ² = (5·6·11 −
  // ½ (2·3 + 2·3)) / 24 = 13.5; z = (1.5 − 7.5) / √13.5; scipy method="approx": 0.10247…
  const Wilcoxon w = WilcoxonSignedRank(std::vector<double>{1, -1, 2, 2, 3});
  EXPECT_FALSE(w.exact);
  EXPECT_EQ(w.r_plus, 13.5);
  EXPECT_EQ(w.r_minus, 1.5);
  EXPECT_NEAR(w.p, std::erfc(6.0 / std::sqrt(13.5) / std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(w.p, 0.10247043485974937, 1e-12);
}

TEST(PairedWilcoxon, ZerosAreDroppedAndSwitchToTheNormalApproximation) {
  // Non-zero: 1, 2, 3, −0.5, 4 (ranks 2, 3, 4, 1, 5): R− = 1, n = 5, σ² = 5·6·11 / 24; scipy:
  // 0.0796158…
  const Wilcoxon w = WilcoxonSignedRank(std::vector<double>{0, 1, 2, 3, -0.5, 4, 0});
  EXPECT_FALSE(w.exact);
  EXPECT_EQ(w.n, 5u);
  EXPECT_EQ(w.r_minus, 1.0);
  EXPECT_NEAR(w.p, 0.07961580146011343, 1e-12);
}

TEST(PairedWilcoxon, MoreThanFiftyDifferencesUseTheNormalApproximation) {
  // d = ±1 … ±60, negative when i is a multiple of 3: scipy 0.016733071607703435.
  std::vector<double> d;
  for (int i = 0; i < 60; ++i) d.push_back((i + 1) * (i % 3 == 0 ? -1.0 : 1.0));
  const Wilcoxon w = WilcoxonSignedRank(d);
  EXPECT_FALSE(w.exact);
  EXPECT_NEAR(w.p, 0.016733071607703435, 1e-12);
}

TEST(PairedWilcoxon, ExactUpToFiftyDifferencesThenNormal) {
  // d = ±1 … ±n, negative when i is a multiple of 3; scipy: n = 50 exact 0.03996834652842374
  // (its approximation would give 0.0402…), n = 51 approximate 0.02568873999366418.
  const auto signs = [](int n) {
    std::vector<double> d;
    for (int i = 0; i < n; ++i) d.push_back((i + 1) * (i % 3 == 0 ? -1.0 : 1.0));
    return d;
  };
  const Wilcoxon fifty = WilcoxonSignedRank(signs(50));
  EXPECT_TRUE(fifty.exact);
  EXPECT_NEAR(fifty.p, 0.03996834652842374, 1e-12);
  const Wilcoxon fifty_one = WilcoxonSignedRank(signs(51));
  EXPECT_FALSE(fifty_one.exact);
  EXPECT_NEAR(fifty_one.p, 0.02568873999366418, 1e-12);
}

TEST(PairedWilcoxon, EveryDifferenceZeroHasNoTest) {
  const Wilcoxon w = WilcoxonSignedRank(std::vector<double>{0, 0, 0});
  EXPECT_EQ(w.n, 0u);
  EXPECT_TRUE(std::isnan(w.p));
}

TEST(PairedSignTest, MatchesTheBinomialByHandAndScipy) {
  // The binomial terms come from lgamma, exact to a few ulp.
  EXPECT_NEAR(SignTestP(0, 5), 2.0 / 32.0, 1e-15);
  EXPECT_NEAR(SignTestP(1, 10), 2.0 * 11.0 / 1024.0, 1e-15);  // 2 (1 + 10) / 2^10
  EXPECT_NEAR(SignTestP(9, 10), 2.0 * 11.0 / 1024.0, 1e-15);
  EXPECT_NEAR(SignTestP(7, 9), 0.1796875, 1e-14);  // 2 (1 + 9 + 36) / 512
  EXPECT_EQ(SignTestP(2, 4), 1.0);
  EXPECT_EQ(SignTestP(4, 9), 1.0);  // 2 · 0.5 exactly, capped at 1
  // scipy.stats.binomtest(4000, 10000).pvalue: far in the tail, without underflow.
  EXPECT_NEAR(SignTestP(4000, 10000) / 1.7404316412268293e-89, 1.0, 1e-9);
  EXPECT_TRUE(std::isnan(SignTestP(0, 0)));
}

TEST(PairedHolm, IsMonotoneCappedAndSkipsUndefined) {
  // m = 4 defined: sorted 0.01·4 = 0.04, 0.03·3 = 0.09, max(0.09, 0.04·2) = 0.09, 0.5·1.
  const std::vector<double> adjusted = HolmAdjust(std::vector<double>{0.01, 0.04, 0.03, kNaN, 0.5});
  ASSERT_EQ(adjusted.size(), 5u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.04);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.09);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.09);
  EXPECT_TRUE(std::isnan(adjusted[3]));
  EXPECT_DOUBLE_EQ(adjusted[4], 0.5);
  // 0.6 · 2 = 1.2 capped at 1, and the larger p cannot fall below it.
  EXPECT_EQ(HolmAdjust(std::vector<double>{0.7, 0.6}), (std::vector<double>{1.0, 1.0}));
}

TEST(PairedPower, FollowsTheDocumentedFormula) {
  // (1.959964 + 0.841621)² / 0.25 + 1.959964² / 2 = 31.396 + 1.921 = 33.32 → 34.
  EXPECT_EQ(PairsForPower(0.5), 34.0);
  EXPECT_EQ(PairsForPower(-0.5), 34.0);
  EXPECT_EQ(PairsForPower(1.0), 10.0);  // 7.849 + 1.921 = 9.77
  EXPECT_EQ(PairsForPower(50.0), 2.0);  // at least 2
  EXPECT_TRUE(std::isnan(PairsForPower(0.0)));
  EXPECT_TRUE(std::isnan(PairsForPower(kNaN)));
}

const std::vector<double> kSample = {-1.2, 0.4, -2.5, -0.3, -1.9, 0.8, -1.1, -0.7, -2.2, 0.1};

TEST(PairedBootstrap, SameSeedSameIntervalAnotherSeedAnother) {
  const Interval a = BootstrapMeanInterval(kSample, 11);
  const Interval b = BootstrapMeanInterval(kSample, 11);
  const Interval c = BootstrapMeanInterval(kSample, 12);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_TRUE(a.low != c.low || a.high != c.high);
  const double mean = -0.86;
  EXPECT_LT(a.low, mean);
  EXPECT_GT(a.high, mean);
  // Inside the sample's range, and roughly mean ± 1.96 s/√n (s = 1.09: ± 0.68).
  EXPECT_GT(a.low, -2.5);
  EXPECT_LT(a.high, 0.8);
  EXPECT_NEAR(a.high - a.low, 2 * 1.96 * 1.0906 / std::sqrt(10.0), 0.25);
}

TEST(PairedBootstrap, TheSameOnAnyThread) {
  Interval here, there;
  std::thread t([&] { there = BootstrapMeanInterval(kSample, 3, 2000); });
  here = BootstrapMeanInterval(kSample, 3, 2000);
  t.join();
  EXPECT_EQ(here.low, there.low);
  EXPECT_EQ(here.high, there.high);
}

TEST(PairedBootstrap, ConstantOrSingleSamplesGiveTheirValue) {
  const Interval constant = BootstrapMeanInterval(std::vector<double>{2.5, 2.5, 2.5}, 1);
  EXPECT_EQ(constant.low, 2.5);
  EXPECT_EQ(constant.high, 2.5);
  const Interval none = BootstrapMeanInterval(std::vector<double>{}, 1);
  EXPECT_TRUE(std::isnan(none.low) && std::isnan(none.high));
}

TEST(PairedDescribe, EffectSizesByHand) {
  // d = 1, 2, 3, −1: mean 1.25, sd √(( 0.0625 + 0.5625 + 3.0625 + 5.0625) / 3) = √2.9167;
  // |d| ranks 1.5, 3, 4, 1.5: R+ = 8.5, R− = 1.5, rank-biserial (8.5 − 1.5) / 10 = 0.7.
  const PairedStatistics s = DescribePaired(std::vector<double>{1, 2, 3, -1}, {5, 1000});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 1.25);
  EXPECT_NEAR(s.cohen_dz, 1.25 / std::sqrt(35.0 / 12.0), 1e-14);
  EXPECT_DOUBLE_EQ(s.rank_biserial, 0.7);
  EXPECT_EQ(s.positive, 3);
  EXPECT_EQ(s.negative, 1);
  EXPECT_NEAR(s.sign_p, 0.625, 1e-15);  // 2 (1 + 4) / 16
  EXPECT_EQ(s.pairs_for_power, PairsForPower(s.cohen_dz));
  const PairedStatistics none = DescribePaired(std::vector<double>{}, {5, 1000});
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.cohen_dz) && std::isnan(none.sign_p));
}

TEST(PairedComparisonTest, PairsOnlyBothFinishedAndHolmsOverEveryPairAndMetric) {
  // Three controllers, two metrics, four samples; NaN: that run did not finish with a value.
  const std::vector<ComparedMetric> metrics = {{Metric::kIae, true}, {Metric::kRmse, false}};
  const std::vector<std::vector<std::vector<double>>> values = {
      {{1, 2, 3, 4}, {1, 1, 1, 1}},
      {{2, kNaN, 5, 5}, {2, 3, 4, 5}},
      {{1, 2, 3, 4}, {kNaN, kNaN, kNaN, kNaN}},
  };
  const std::vector<PairedComparison> pairs = CompareControllers(values, metrics, {1, 500});
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].a, 0u);
  EXPECT_EQ(pairs[0].b, 1u);
  EXPECT_EQ(pairs[2].a, 1u);
  EXPECT_EQ(pairs[2].b, 2u);
  const PairedStatistics& a_b_iae = pairs[0].blocks[0].stats;
  EXPECT_EQ(a_b_iae.n, 3u);  // sample 1 left out
  EXPECT_DOUBLE_EQ(a_b_iae.mean, (-1.0 - 2.0 - 1.0) / 3.0);
  EXPECT_EQ(pairs[1].blocks[0].stats.zeros, 4);  // a and c equal: no test
  EXPECT_TRUE(std::isnan(pairs[1].blocks[0].wilcoxon_p_holm));
  EXPECT_EQ(pairs[1].blocks[1].stats.n, 0u);  // c has no rmse
  // The family: the defined Wilcoxon p of all six blocks (three of them), Holm by hand.
  std::vector<double> p;
  for (const PairedComparison& pair : pairs) {
    for (const PairedBlock& block : pair.blocks) p.push_back(block.stats.wilcoxon.p);
  }
  const std::vector<double> holm = HolmAdjust(p);
  std::size_t k = 0, defined = 0;
  for (const PairedComparison& pair : pairs) {
    for (const PairedBlock& block : pair.blocks) {
      if (!std::isnan(holm[k])) ++defined;
      EXPECT_EQ(std::isnan(block.wilcoxon_p_holm), std::isnan(holm[k]));
      if (!std::isnan(holm[k])) EXPECT_EQ(block.wilcoxon_p_holm, holm[k]);
      ++k;
    }
  }
  EXPECT_EQ(defined, 3u);
}

TEST(PairedComparisonTest, SentencesSayWhichIsLowerOnlyWhenTheIntervalExcludesZero) {
  PairedBlock block;
  block.metric = {Metric::kIae, false};
  block.stats.n = 40;
  block.stats.mean = 1.66;
  block.stats.interval = {0.5, 2.82};
  block.wilcoxon_p_holm = 0.011;
  EXPECT_EQ(PairedSentence(block, "ABFTSMC", "PID"),
            "PID's IAE is lower than ABFTSMC's by 1.66 deg·s (95 % interval 0.5–2.82) on 40 "
            "samples, p = 0.011 after correction.");
  block.stats.mean = -1.66;
  block.stats.interval = {-2.82, -0.5};
  EXPECT_EQ(PairedSentence(block, "PID", "ABFTSMC"),
            "PID's IAE is lower than ABFTSMC's by 1.66 deg·s (95 % interval 0.5–2.82) on 40 "
            "samples, p = 0.011 after correction.");
  block.wilcoxon_p_holm = 0.25;
  EXPECT_EQ(PairedSentence(block, "PID", "ABFTSMC"),
            "PID's IAE is lower than ABFTSMC's by 1.66 deg·s (95 % interval 0.5–2.82) on 40 "
            "samples, p = 0.250 after correction: not significant at 0.05, too few samples to "
            "be sure.");
  block.stats.interval = {-2.82, 0.1};
  block.metric.score = true;
  block.wilcoxon_p_holm = 0.2;
  EXPECT_EQ(PairedSentence(block, "PID", "ABFTSMC"),
            "PID and ABFTSMC do not differ clearly in score (IAE): PID − ABFTSMC = -1.66 deg·s "
            "(95 % interval -2.82 to 0.1) on 40 samples, p = 0.200 after correction.");
}

}  // namespace
}  // namespace eodbench
