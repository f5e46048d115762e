// The main() of every test binary. It loads the plugins of EODBENCH_PLUGIN_PATH into the
// catalog before GoogleTest instantiates the tests that go over the catalog's laws, which
// happens while it reads its flags: the catalog loads nothing by itself. Two checks make a
// run that tests less than it was asked to fail instead of passing:
//  - EODBENCH_EXPECT_LAWS=N: the catalog must hold N closed-loop laws (the FifthLaw tests set
//    it to 5), so that a plugin that did not load is not a green run over four;
//  - a --gtest_filter that selects no test is a failure, not "0 tests, passed".
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "bench/catalog/control_laws.h"
#include "bench/catalog/plugins.h"

int main(int argc, char** argv) {
  try {
    eodbench::LoadPlugins(eodbench::PluginPathLibraries());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "EODBENCH_PLUGIN_PATH: %s\n", e.what());
    return 2;
  }
  if (const char* expected = std::getenv("EODBENCH_EXPECT_LAWS")) {
    const std::string names = eodbench::JoinNames(eodbench::ClosedLoopLawNames());
    if (std::to_string(eodbench::ClosedLoopLawNames().size()) != expected) {
      std::fprintf(stderr,
                   "EODBENCH_EXPECT_LAWS: expected %s closed-loop laws, the catalog has %s\n",
                   expected, names.c_str());
      return 1;
    }
  }
  ::testing::InitGoogleTest(&argc, argv);
  const int result = RUN_ALL_TESTS();
  const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
  if (result == 0 && !GTEST_FLAG_GET(list_tests) && unit.total_test_count() > 0 &&
      unit.test_to_run_count() == 0) {
    std::fprintf(stderr, "--gtest_filter=%s selects none of the %d tests\n",
                 GTEST_FLAG_GET(filter).c_str(), unit.total_test_count());
    return 1;
  }
  return result;
}
