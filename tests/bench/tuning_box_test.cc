// What `eodbench tune` may search for each law of the catalog must exist, fit the
// parameter's own range, contain the frozen default, and be searchable on its scale.
#include "bench/catalog/tuning_box.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "bench/catalog/control_laws.h"

namespace eodbench {
namespace {

class TuningBoxTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TuningBoxTest, NamesParametersWithinTheirRangesAroundTheDefaults) {
  const LawEntry* entry = FindInCatalog(GetParam());
  ASSERT_NE(entry, nullptr);
  const ParameterList defaults = entry->law.defaults();
  EXPECT_FALSE(entry->tuning.empty()) << "a built-in law without a tuning box";
  std::set<std::string> seen;
  for (const TunedParameter& t : entry->tuning) {
    EXPECT_TRUE(seen.insert(t.name).second) << "tuned twice: " << t.name;
    const Parameter* p = FindParameter(defaults, t.name);
    ASSERT_NE(p, nullptr) << "tuned parameter " << t.name << " is not a parameter";
    EXPECT_LT(t.lower, t.upper) << t.name;
    EXPECT_GE(t.lower, p->min) << t.name;
    EXPECT_LE(t.upper, p->max) << t.name;
    EXPECT_GE(t.start, t.lower) << t.name;
    EXPECT_LE(t.start, t.upper) << t.name;
    if (t.log) {
      EXPECT_GT(t.lower, 0.0) << t.name;
    }
    for (double v : p->value) {
      EXPECT_GE(v, t.lower) << t.name << ": the default is outside the search box";
      EXPECT_LE(v, t.upper) << t.name << ": the default is outside the search box";
    }
  }
}

std::vector<std::string> CatalogLawNames() {
  std::vector<std::string> names;
  return ClosedLoopLawNames();
}

INSTANTIATE_TEST_SUITE_P(EveryLaw, TuningBoxTest, ::testing::ValuesIn(CatalogLawNames()),
                         [](const auto& info) { return info.param; });

TEST(TuningBoxTest, ReplayHasNoBox) {
  ASSERT_NE(FindInCatalog("replay"), nullptr);
  EXPECT_TRUE(FindInCatalog("replay")->tuning.empty());
}

}  // namespace
}  // namespace eodbench
