#ifndef EODBENCH_TESTS_BENCH_TEST_PATHS_H_
#define EODBENCH_TESTS_BENCH_TEST_PATHS_H_

#include <filesystem>

#include "tests/build_paths.h"

namespace eodbench::testing {

inline std::filesystem::path SourceDir() { return build_paths::SourceDir(); }
inline std::filesystem::path ModelPath() { return SourceDir() / "models" / "eod3.xml"; }
inline std::filesystem::path ScenarioPath(const char* name) {
  return SourceDir() / "scenarios" / (std::string(name) + ".json");
}

}  // namespace eodbench::testing

#endif  // EODBENCH_TESTS_BENCH_TEST_PATHS_H_
