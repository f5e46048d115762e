// What `eodbench tune` warns about (bench/tuning/tuner.h, TuningWarnings): a tuned value on or
// within kNearBoundFraction of its box's range of a bound, on the box's own scale, and a result
// worse than the defaults'.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/tuning/tuner.h"

namespace eodbench {
namespace {

// A result with the one parameter k2 at `value`, J better than the defaults'.
TuningResult At(double value) {
  TuningResult r;
  r.parameters = {{"k2", "1", "a gain", 0.01, 1000.0, false, {value}}};
  r.default_objective = 2.0;
  r.best_objective = 1.0;
  return r;
}

std::vector<std::string> Warnings(double value, double lower, double upper, bool log) {
  return TuningWarnings(At(value), {{"k2", lower, upper, log, lower}});
}

TEST(TuningWarnings, AValueWithinTwoPercentOfALinearBoxsRangeIsNearItsBound) {
  // 1.07 in [1, 5]: 0.07 / 4 = 1.75 % of the range above the lower bound.
  const std::vector<std::string> w = Warnings(1.07, 1.0, 5.0, false);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0],
            "k2 = 1.07 is near the lower bound of its box [1, 5], 1.8 % of its range from it "
            "(warned within 2 %): the best value may lie outside (widen it with --bound "
            "k2=LOWER:UPPER or --box)");
  // 4.95 in [1, 5]: 1.25 % below the upper bound.
  const std::vector<std::string> upper = Warnings(4.95, 1.0, 5.0, false);
  ASSERT_EQ(upper.size(), 1u);
  EXPECT_NE(upper[0].find("k2 = 4.95 is near the upper bound of its box [1, 5], 1.2 % of its "
                          "range from it"),
            std::string::npos)
      << upper[0];
}

TEST(TuningWarnings, JustOutsideTwoPercentOrInTheMiddleNothingIsSaid) {
  EXPECT_TRUE(Warnings(1.09, 1.0, 5.0, false).empty());  // 2.25 %
  EXPECT_TRUE(Warnings(3.0, 1.0, 5.0, false).empty());
  EXPECT_TRUE(Warnings(4.91, 1.0, 5.0, false).empty());  // 2.25 % below the upper bound
}

// On a log-scaled box the distance is measured in log space, the scale the search moves on:
// 1.07 is 4.2 % of log(5) - log(1) from the lower bound of [1, 5] (nothing said), but 1.5 % of
// log(100) - log(1) in [1, 100].
TEST(TuningWarnings, ALogScaledBoxIsMeasuredInLogSpace) {
  EXPECT_TRUE(Warnings(1.07, 1.0, 5.0, true).empty());
  const std::vector<std::string> w = Warnings(1.07, 1.0, 100.0, true);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("k2 = 1.07 is near the lower bound of its box [1, 100], 1.5 % of its range "
                      "(in log scale) from it (warned within 2 %)"),
            std::string::npos)
      << w[0];
  // 95 in [1, 100] is 99 % of the linear range but 1.1 % of the log range below the top.
  EXPECT_EQ(Warnings(95.0, 1.0, 100.0, true).size(), 1u);
  EXPECT_TRUE(Warnings(95.0, 1.0, 100.0, false).empty());
}

TEST(TuningWarnings, AValueOnABoundIsSaidToBeOnIt) {
  const std::vector<std::string> w = Warnings(3.0, 2.0, 3.0, true);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("k2 = 3 is on the upper bound of its box [2, 3]: the best value may lie "
                      "outside"),
            std::string::npos)
      << w[0];
}

TEST(TuningWarnings, AResultWorseThanTheDefaultsIsWarnedAbout) {
  TuningResult r = At(3.0);
  r.best_objective = 5.0;
  const std::vector<std::string> w = TuningWarnings(r, {{"k2", 1.0, 5.0, false, 1.0}});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("the tuned J = 5 is worse than the defaults' J = 2"), std::string::npos)
      << w[0];
}

}  // namespace
}  // namespace eodbench
