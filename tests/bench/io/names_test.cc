// The one rule for names that become parts of file names (bench/io/names.h).
#include "bench/io/names.h"

#include <gtest/gtest.h>

#include <string>

#include "bench/catalog/control_laws.h"

namespace eodbench {
namespace {

TEST(SafeName, AcceptsWhatTheRuleSaysAndNothingElse) {
  for (const char* ok : {"pid", "real-arm-exp1", "a", "A_b.c-d", "_x", "0", "stsmc.v2"}) {
    EXPECT_TRUE(IsSafeName(ok)) << ok;
  }
  EXPECT_TRUE(IsSafeName(std::string(64, 'x')));
  for (const std::string& bad :
       {std::string(), std::string(65, 'x'), std::string("a/../../../../x"), std::string(".."),
        std::string(".hidden"), std::string("-rf"), std::string("a b"), std::string("a,b"),
        std::string("a\"b"), std::string("pid\ncopy"), std::string("a\rb"), std::string("x\\y"),
        std::string("caf\xC3\xA9"), std::string("\xFF\xFE"), std::string("a\0b", 3)}) {
    EXPECT_FALSE(IsSafeName(bad)) << QuotedName(bad);
  }
}

TEST(SafeName, QuotedNamesAreOneLineOfPrintableAscii) {
  EXPECT_EQ(QuotedName("pid"), "'pid'");
  EXPECT_EQ(QuotedName("pid\ncopy"), "'pid\\x0Acopy'");
  EXPECT_EQ(QuotedName("it's"), "'it\\x27s'");
  EXPECT_EQ(QuotedName("\xFF"), "'\\xFF'");
}

// Every built-in law's name follows the rule (a plugin's is checked as it loads).
TEST(SafeName, EveryBuiltInLawFollowsTheRule) {
  for (const LawEntry& e : Catalog()) EXPECT_TRUE(IsSafeName(e.law.name)) << e.law.name;
}

}  // namespace
}  // namespace eodbench
