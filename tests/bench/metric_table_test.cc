// The metric table (bench/metrics/metric_table.h): one row per metric, keys unique and found
// again, each accessor reads the field it names, and the capabilities as the reports use them.
#include "bench/metrics/metric_table.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace eodbench {
namespace {

std::string ThrownMessage(std::string_view key, bool MetricInfo::*flag = nullptr) {
  try {
    MetricFromKey(key, flag);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

std::vector<std::string> Keys(const std::vector<Metric>& metrics) {
  std::vector<std::string> keys;
  for (Metric m : metrics) keys.emplace_back(MetricKey(m));
  return keys;
}

TEST(MetricTable, EveryKeyIsUniqueAndLooksUpItsOwnRow) {
  std::set<std::string_view> keys, names;
  for (const MetricInfo& info : Metrics()) {
    EXPECT_TRUE(keys.insert(info.key).second) << info.key;
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_FALSE(info.unit.empty()) << info.key;
    EXPECT_FALSE(info.description.empty()) << info.key;
    EXPECT_EQ(&MetricInfoOf(info.metric), &info) << info.key;
    EXPECT_EQ(MetricKey(info.metric), info.key);
    EXPECT_EQ(FindMetric(info.key), info.metric) << info.key;
    EXPECT_EQ(MetricFromKey(info.key), info.metric) << info.key;
  }
  EXPECT_EQ(keys.size(), Metrics().size());
  EXPECT_FALSE(FindMetric("RMSE").has_value());  // keys are case-sensitive
  EXPECT_FALSE(FindMetric("").has_value());
}

TEST(MetricTable, AnUnknownKeyIsRefusedWithTheChoices) {
  EXPECT_EQ(ThrownMessage("speed"),
            "expected one of rmse, iae, rmse_10s, iae_paper, settling_time, steady_rmse, "
            "limit_cycle, max_error_after_settling, effort, saturation_fraction, chattering, "
            "peak_deviation, recovery_time, overshoot, rise_time, peak_time, tool_rmse, "
            "tool_steady_rmse, tool_limit_cycle, got \"speed\"");
  // A metric of the table that the flag does not allow is refused like an unknown one.
  EXPECT_EQ(ThrownMessage("settling_time", &MetricInfo::campaign_score),
            "expected one of rmse, iae, rmse_10s, iae_paper, steady_rmse, limit_cycle, effort, "
            "got \"settling_time\"");
  EXPECT_EQ(MetricFromKey("effort", &MetricInfo::campaign_score), Metric::kEffort);
}

// Every field its own value, so that an accessor reading the wrong one is seen.
JointMetrics HandFilled() {
  JointMetrics m;
  m.tracking.rmse = 1.0;
  m.tracking.iae = 2.0;
  m.tracking.rmse_10s = 3.0;
  m.tracking.iae_paper = 4.0;
  m.tracking.settling_time = 5.0;
  m.tracking.steady_rmse = 6.0;
  m.tracking.limit_cycle = 7.0;
  m.tracking.max_error_after_settling = 8.0;
  m.tracking.overshoot = 16.0;
  m.tracking.rise_time = 17.0;
  m.tracking.peak_time = 18.0;
  m.control = JointControlMetrics{9.0, 10.0, 11.0};
  DisturbanceMetrics knock;
  knock.peak_deviation = 13.0;
  knock.recovery_time = 14.0;
  m.disturbances.push_back(knock);
  knock.peak_deviation = 12.0;
  knock.recovery_time = 15.0;
  m.disturbances.push_back(knock);
  return m;
}

// Each row has the accessor of its scope and only that one; only joint metrics are joint keys.
TEST(MetricTable, EachRowHasTheAccessorOfItsScope) {
  for (const MetricInfo& info : Metrics()) {
    SCOPED_TRACE(std::string(info.key));
    const bool joint = info.scope == MetricScope::kJoint;
    EXPECT_EQ(info.value != nullptr, joint);
    EXPECT_EQ(info.tool_value != nullptr, !joint);
    if (!joint) EXPECT_FALSE(info.joint_key);
  }
}

TEST(MetricTable, EachAccessorReadsTheFieldItNames) {
  const JointMetrics m = HandFilled();
  const std::map<Metric, double> expected = {
      {Metric::kRmse, 1.0},
      {Metric::kIae, 2.0},
      {Metric::kRmse10s, 3.0},
      {Metric::kIaePaper, 4.0},
      {Metric::kSettlingTime, 5.0},
      {Metric::kSteadyRmse, 6.0},
      {Metric::kLimitCycle, 7.0},
      {Metric::kMaxErrorAfterSettling, 8.0},
      {Metric::kEffort, 9.0},
      {Metric::kSaturationFraction, 10.0},
      {Metric::kChattering, 11.0},
      {Metric::kPeakDeviation, 13.0},  // the larger of the two knocks'
      {Metric::kRecoveryTime, 15.0},   // the slower of the two
      {Metric::kOvershoot, 16.0},
      {Metric::kRiseTime, 17.0},
      {Metric::kPeakTime, 18.0},
  };
  ToolMetrics tool;
  tool.rmse = 19.0;
  tool.steady_rmse = 20.0;
  tool.limit_cycle = 21.0;
  const std::map<Metric, double> expected_tool = {
      {Metric::kToolRmse, 19.0},
      {Metric::kToolSteadyRmse, 20.0},
      {Metric::kToolLimitCycle, 21.0},
  };
  ASSERT_EQ(expected.size() + expected_tool.size(), Metrics().size());
  for (const auto& [metric, value] : expected) {
    EXPECT_EQ(MetricInfoOf(metric).scope, MetricScope::kJoint) << MetricKey(metric);
    EXPECT_EQ(MetricValue(metric, m), value) << MetricKey(metric);
  }
  for (const auto& [metric, value] : expected_tool) {
    EXPECT_EQ(MetricInfoOf(metric).scope, MetricScope::kTool) << MetricKey(metric);
    EXPECT_EQ(MetricInfoOf(metric).unit, "mm") << MetricKey(metric);
    EXPECT_EQ(MetricValue(metric, tool), value) << MetricKey(metric);
  }
  tool.steady_rmse.reset();
  EXPECT_FALSE(MetricValue(Metric::kToolSteadyRmse, tool).has_value());
}

TEST(MetricTable, ValuesThatAreNoneAndTheDefaultsWithoutPulses) {
  JointMetrics m = HandFilled();
  m.tracking.settling_time.reset();
  m.tracking.steady_rmse.reset();
  m.tracking.max_error_after_settling.reset();
  m.control.reset();
  m.disturbances[1].recovery_time.reset();  // one knock never recovered from
  for (Metric none :
       {Metric::kSettlingTime, Metric::kSteadyRmse, Metric::kMaxErrorAfterSettling, Metric::kEffort,
        Metric::kSaturationFraction, Metric::kChattering, Metric::kRecoveryTime}) {
    EXPECT_FALSE(MetricValue(none, m).has_value()) << MetricKey(none);
  }
  EXPECT_EQ(MetricValue(Metric::kPeakDeviation, m), 13.0);
  m.disturbances.clear();
  EXPECT_EQ(MetricValue(Metric::kPeakDeviation, m), 0.0);
  EXPECT_EQ(MetricValue(Metric::kRecoveryTime, m), 0.0);
}

// What each report uses, as it was before the table: runs.csv's columns (campaigns/README.md)
// and each joint's JSON keys, the thresholds' gated metrics, a campaign's possible scores.
TEST(MetricTable, CapabilitiesAreTheReportsOwn) {
  EXPECT_EQ(Keys(MetricsWith(&MetricInfo::joint_key)),
            (std::vector<std::string>{"rmse", "iae", "rmse_10s", "iae_paper", "settling_time",
                                      "steady_rmse", "limit_cycle", "max_error_after_settling",
                                      "effort", "saturation_fraction", "chattering", "overshoot",
                                      "rise_time", "peak_time"}));
  EXPECT_EQ(Keys(MetricsIn(MetricScope::kTool)),
            (std::vector<std::string>{"tool_rmse", "tool_steady_rmse", "tool_limit_cycle"}));
  EXPECT_EQ(
      Keys(MetricsWith(&MetricInfo::gated)),
      (std::vector<std::string>{"rmse", "iae", "settling_time", "steady_rmse", "limit_cycle"}));
  EXPECT_EQ(Keys(MetricsWith(&MetricInfo::campaign_score)),
            (std::vector<std::string>{"rmse", "iae", "rmse_10s", "iae_paper", "steady_rmse",
                                      "limit_cycle", "effort"}));
  for (const MetricInfo& info : Metrics()) EXPECT_TRUE(info.lower_is_better) << info.key;
}

TEST(MetricTable, BetterIsLowerAndNoneIsWorstOfAll) {
  EXPECT_TRUE(MetricBetter(Metric::kRmse, 1.0, 2.0));
  EXPECT_FALSE(MetricBetter(Metric::kRmse, 2.0, 1.0));
  EXPECT_FALSE(MetricBetter(Metric::kRmse, 1.0, 1.0));
  EXPECT_TRUE(MetricBetter(Metric::kSettlingTime, 100.0, std::nullopt));
  EXPECT_FALSE(MetricBetter(Metric::kSettlingTime, std::nullopt, 100.0));
  EXPECT_FALSE(MetricBetter(Metric::kSettlingTime, std::nullopt, std::nullopt));
}

}  // namespace
}  // namespace eodbench
