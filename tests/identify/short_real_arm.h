#ifndef EODBENCH_TESTS_IDENTIFY_SHORT_REAL_ARM_H_
#define EODBENCH_TESTS_IDENTIFY_SHORT_REAL_ARM_H_

// Short copies of the real-arm scenarios, for tests that run `eodbench identify` end to end
// cheaply: the procedure is the same, the runs are a tenth as long.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/build_paths.h"

namespace eodbench::testing {

namespace fs = std::filesystem;

inline std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A copy of the real-arm scenarios whose model path still resolves (../../models), each cut
// short to keep the test cheap: exp1 to 3 s (its joints settle within about 1 s), exp2 and exp3
// to 4 s with their steps at a fifth of their times (every step still taken). Every key keeps
// its place, as --write-scenarios keeps it.
inline fs::path CopyScenarios(const fs::path& root) {
  fs::create_directories(root / "scenarios" / "real-arm");
  fs::create_directory_symlink(fs::path(build_paths::SourceDir()) / "models", root / "models");
  for (const char* e : {"exp1.json", "exp2.json", "exp3.json"}) {
    auto scenario = nlohmann::ordered_json::parse(
        Read(fs::path(build_paths::SourceDir()) / "scenarios" / "real-arm" / e));
    const double duration = scenario["reference"]["type"] == "steps" ? 4.0 : 3.0;
    if (scenario["reference"]["type"] == "steps") {
      for (auto& step : scenario["reference"]["table"]) {
        step["t"] = step["t"].get<double>() * duration / scenario["duration"].get<double>();
      }
    }
    scenario["duration"] = duration;
    std::ofstream(root / "scenarios" / "real-arm" / e) << scenario.dump(2) << "\n";
  }
  // One precision scenario and the evidence campaign, which --write-scenarios rewrites too.
  fs::create_directories(root / "scenarios" / "precision");
  fs::copy_file(fs::path(build_paths::SourceDir()) / "scenarios" / "precision" / "knocks.json",
                root / "scenarios" / "precision" / "knocks.json");
  fs::create_directories(root / "campaigns");
  fs::copy_file(fs::path(build_paths::SourceDir()) / "campaigns" / "real-arm.json",
                root / "campaigns" / "real-arm.json");
  return root / "scenarios" / "real-arm";
}

}  // namespace eodbench::testing

#endif  // EODBENCH_TESTS_IDENTIFY_SHORT_REAL_ARM_H_
