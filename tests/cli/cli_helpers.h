#ifndef EODBENCH_TESTS_CLI_CLI_HELPERS_H_
#define EODBENCH_TESTS_CLI_CLI_HELPERS_H_

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/build_paths.h"

namespace eodbench::testing {

struct Outcome {
  int code;
  std::string output;  // stdout and stderr together
};

// Runs a shell command and collects its stdout (add 2>&1 for stderr); the exit code, or
// 128 + the signal that killed the shell.
inline Outcome Shell(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), output};
}

// Runs the eodbench binary with `arguments` (a shell word list, which may end in redirections)
// and collects what it says, stdout and stderr together; `environment` ("NAME=value ...") is
// set for that run only. Stdin is /dev/null, and a run that hangs (on a FIFO, at a prompt) is
// killed after 120 s and reported as exit code 124, so that a hang fails instead of blocking
// the suite.
inline Outcome Eodbench(const std::string& arguments, const std::string& environment = "") {
  // The redirections come first, so that `arguments` may redirect stdout on its own
  // ("> /dev/full", ">&-") while stderr still reaches us.
  return Shell("/usr/bin/timeout -k 5 120 " +
               (environment.empty() ? "" : "env " + environment + " ") +
               std::string(build_paths::EodbenchBinary()) + " 2>&1 < /dev/null " + arguments);
}

// A valid scenario with the members of `key_value` ("\"duration\": 0, ...", JSON object members)
// added, replacing the base's members of the same name: duplicate keys are refused.
inline std::string ScenarioWith(const std::string& key_value) {
  nlohmann::json scenario = {
      {"model", std::string(build_paths::SourceDir()) + "/models/eod3.xml"},
      {"duration", 1},
      {"initial_pose", {90, 120, 90}},
      {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {100, 130, 100}}}}}}}};
  if (!key_value.empty()) {
    const nlohmann::json extra = nlohmann::json::parse("{" + key_value + "}");
    for (const auto& [key, value] : extra.items()) scenario[key] = value;
  }
  return scenario.dump();
}

inline std::string RepoScenario(const std::string& name) {
  return std::string(build_paths::SourceDir()) + "/scenarios/" + name + ".json";
}

// A fresh, empty scratch folder named after the running test and process; removed by the
// caller. ctest runs the tests of one binary as separate processes at once, and two checkouts
// may run their suites at once, so the folder is named after the test that asks for it and its
// process too: two tests never share one.
inline std::filesystem::path ScratchFolder(const std::string& name) {
  // (A short hash of the test's name, so that paths stay short enough for a socket's.)
  std::string test;
  if (const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    const size_t h =
        std::hash<std::string>{}(std::string(info->test_suite_name()) + "." + info->name());
    char hex[16];
    std::snprintf(hex, sizeof hex, "_%08zx", h & 0xffffffffu);
    test = hex;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("eodbench_" + name + test + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace eodbench::testing

#endif  // EODBENCH_TESTS_CLI_CLI_HELPERS_H_
