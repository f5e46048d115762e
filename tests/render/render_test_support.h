#ifndef EODBENCH_TESTS_RENDER_RENDER_TEST_SUPPORT_H_
#define EODBENCH_TESTS_RENDER_RENDER_TEST_SUPPORT_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "bench/plant/mujoco_model.h"
#include "bench/render/arm_renderer.h"
#include "bench/render/image.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "bench/runner/simulation.h"
#include "bench/scenario/scenario.h"
#include "tests/bench/test_paths.h"

namespace eodbench::testing {

// A short open-loop run: `seconds` of exp2's start with a voltage schedule that moves all
// three joints, and `payload` kg at the end effector.
inline Scenario ShortScenario(double seconds, double payload = 0.0) {
  const nlohmann::json json = {
      {"model", ModelPath().string()},
      {"duration", seconds},
      {"initial_pose", {90, 120, 90}},
      {"payload_mass", payload},
      {"reference", {{"type", "steps"}, {"table", {{{"t", 0}, {"q", {100, 130, 100}}}}}}},
      {"voltages", {{0, 12, 12, -12}, {0.5, -6, 3, 12}}}};
  return ParseScenario(json, "short.json", SourceDir() / "scenarios");
}

inline RunResult RunReplay(const Scenario& scenario, const mjModel& model) {
  const NominalModel nominal_model(ControllerView(model));
  const ControllerContext context{&nominal_model, scenario.control_period};
  const RunPlan built = MakeRunPlan(scenario, context, {.law = "replay"});
  return Simulate(scenario, model, *built.controller);
}

inline RenderSettings Sized(int width, int height) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  return settings;
}

// Distinct colours in an image: a blank (or single-colour) frame has one or two.
inline size_t DistinctColours(const Image& image) {
  std::set<unsigned> colours;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    colours.insert(image.rgb[i] << 16 | image.rgb[i + 1] << 8 | image.rgb[i + 2]);
  }
  return colours.size();
}

inline double ColourDistance(const unsigned char* a, const unsigned char* b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

// A new empty folder, unique to the running test and process (ctest runs tests in parallel).
inline std::filesystem::path FreshFolder(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("eodbench_render_" + name + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
       std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace eodbench::testing

#endif  // EODBENCH_TESTS_RENDER_RENDER_TEST_SUPPORT_H_
