// controllers/common/signals.h: the per-joint expansion and what a unit and a table may be.
#include "controllers/common/signals.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace eodbench {
namespace {

TEST(PerJointSignals, ExpandsEachGroupToItsThreeJointsInGroupOrder) {
  const std::vector<SignalInfo> signals =
      PerJointSignals({{"error", "rad", "tracking error"}, {"s", "rad/s", "surface"}});
  ASSERT_EQ(signals.size(), 6u);
  const char* names[] = {"error1", "error2", "error3", "s1", "s2", "s3"};
  for (size_t k = 0; k < signals.size(); ++k) {
    EXPECT_EQ(signals[k].name, names[k]);
    EXPECT_EQ(signals[k].unit, k < 3 ? "rad" : "rad/s");
    EXPECT_EQ(signals[k].description, k < 3 ? "tracking error" : "surface");
  }
}

TEST(SignalUnitProblem, AcceptsTheUnitsOfTheLaws) {
  for (const char* unit :
       {"rad", "rad/s", "rad/s^2", "1/s", "V", "1", "rad^(1-delta)/s", "V*s/rad", "m.s-1", "N*m"}) {
    EXPECT_EQ(SignalUnitProblem(unit), "") << unit;
  }
}

TEST(SignalUnitProblem, RefusesWhatWouldBreakAColumnName) {
  EXPECT_NE(SignalUnitProblem(""), "");
  EXPECT_NE(SignalUnitProblem("-"), "");  // dimensionless is "1"
  for (const char* unit :
       {"rad s", "rad,s", "rad]", "[rad", "\"rad\"", "rad\n", "°", "rad(", "rad)/s(", "rad)("}) {
    EXPECT_NE(SignalUnitProblem(unit), "") << unit;
  }
}

TEST(SignalTableProblem, NamesTheFirstBadSignal) {
  EXPECT_EQ(SignalTableProblem(PerJointSignals({{"s", "rad/s", "surface"}})), "");
  const std::vector<SignalInfo> twice = {{"s1", "rad/s", "a"}, {"s1", "rad/s", "b"}};
  EXPECT_EQ(SignalTableProblem(twice), "signal s1 appears twice");
  const std::vector<SignalInfo> no_joint = {{"s", "rad/s", "a"}};
  EXPECT_EQ(SignalTableProblem(no_joint), "signal name 's' is not snake_case ending in 1..3");
  const std::vector<SignalInfo> dash = {{"s1", "-", "a"}};
  EXPECT_EQ(SignalTableProblem(dash),
            "signal s1: its unit is \"-\"; a dimensionless signal's unit is \"1\"");
}

}  // namespace
}  // namespace eodbench
