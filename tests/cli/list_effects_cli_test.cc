// eodbench --list-effects [--json]: the effect table (bench/plant/effect_table.h) as it is, for
// people and for scripts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "bench/plant/effect_table.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

using testing::Eodbench;

TEST(ListEffects, JsonIsTheTableInItsOrder) {
  const testing::Outcome out = Eodbench("--list-effects --json 2>/dev/null");
  ASSERT_EQ(out.code, 0) << out.output;
  const nlohmann::json listed = nlohmann::json::parse(out.output)["effects"];
  ASSERT_EQ(listed.size(), Effects().size());
  for (size_t i = 0; i < listed.size(); ++i) {
    const EffectEntry& e = Effects()[i];
    const nlohmann::json& j = listed[i];
    SCOPED_TRACE(e.key);
    EXPECT_EQ(j["key"], e.key);
    EXPECT_EQ(j["section"], EffectSectionKey(e.section));
    EXPECT_EQ(j["pointer"], e.Pointer());
    EXPECT_EQ(j["unit"], e.unit);
    EXPECT_EQ(j["legal"], nlohmann::json({e.legal.min, e.legal.max}));
    EXPECT_EQ(j["prior"], nlohmann::json({e.prior.min, e.prior.max}));
    EXPECT_EQ(j["physical"], nlohmann::json({e.physical.min, e.physical.max}));
    EXPECT_EQ(j["off"], e.off);
    EXPECT_EQ(j["absent_is_off"], e.optional());
    EXPECT_EQ(j["whole"], e.whole());
    EXPECT_EQ(j["per_joint"], e.per_joint());
  }
}

TEST(ListEffects, TextNamesEveryKeyWhereverTheFlagStands) {
  for (const char* arguments : {"--list-effects", "--list-effects run"}) {
    const testing::Outcome out = Eodbench(arguments);
    ASSERT_EQ(out.code, 0) << arguments << ": " << out.output;
    for (const EffectEntry& e : Effects())
      EXPECT_NE(out.output.find(e.Path()), std::string::npos) << e.key;
  }
}

TEST(ListEffects, LostOutputIsExitTwo) {
  const testing::Outcome out = Eodbench("--list-effects --json > /dev/full");
  EXPECT_EQ(out.code, 2) << out.output;
  EXPECT_NE(out.output.find("stdout"), std::string::npos) << out.output;
}

}  // namespace
}  // namespace eodbench
