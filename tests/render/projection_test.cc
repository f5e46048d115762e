// A known pose puts the end effector where the camera's projection says: the pixel there is
// the arm's, not the background's (the same view of a model whose arm is invisible).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "bench/render/arm_renderer.h"
#include "tests/render/render_test_support.h"

namespace eodbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct View {
  std::string name;
  int width;
  int height;
  CameraView camera;
  std::vector<Vec3> poses_deg;  // each in the image: the default camera frames the experiments'
};

void PrintTo(const View& view, std::ostream* out) { *out << view.name; }

// The experiments' references (exp2 and exp3 steps, exp1's start) and the corners of their
// ranges, where the end effector comes nearest the image's edges.
const std::vector<Vec3> kExperimentPoses = {
    Vec3(100, 130, 100), Vec3(85, 150, 85),   Vec3(120, 145, 80), Vec3(85, 115, 110),
    Vec3(70, 165, 70),   Vec3(130, 110, 130), Vec3(70, 110, 130), Vec3(130, 165, 70)};

class Projection : public ::testing::TestWithParam<View> {};

RenderSettings SettingsOf(const View& view) {
  RenderSettings settings;
  settings.width = view.width;
  settings.height = view.height;
  settings.camera = view.camera;
  return settings;
}

TEST_P(Projection, LookAtPointIsTheImageCentre) {
  const ModelPtr model = LoadModel(testing::ModelPath());
  const RenderSettings settings = SettingsOf(GetParam());
  ArmRenderer renderer(*model, settings);
  renderer.RenderFrame(Vec3(0, 0, 0), std::nullopt, {});
  const Vec3 lookat(settings.camera.lookat[0], settings.camera.lookat[1],
                    settings.camera.lookat[2]);
  const auto pixel = renderer.Project(lookat);
  ASSERT_TRUE(pixel);
  EXPECT_NEAR((*pixel)[0], settings.width / 2.0, 1e-3);
  EXPECT_NEAR((*pixel)[1], settings.height / 2.0, 1e-3);
}

TEST_P(Projection, EndEffectorPixelIsTheArmNotTheBackground) {
  const ModelPtr model = LoadModel(testing::ModelPath());
  const RenderSettings settings = SettingsOf(GetParam());
  ArmRenderer renderer(*model, settings);
  // Everything but the world body's geoms transparent: the background behind the arm.
  ModelPtr hidden = CopyModel(*model);
  for (int g = 0; g < hidden->ngeom; ++g) {
    if (hidden->geom_bodyid[g] != 0) hidden->geom_rgba[4 * g + 3] = 0;
  }
  for (int s = 0; s < hidden->nsite; ++s) hidden->site_rgba[4 * s + 3] = 0;
  ArmRenderer empty(*hidden, settings);
  const Caption none;
  for (const Vec3& q_deg : GetParam().poses_deg) {
    const Vec3 q = q_deg * kDeg;
    const Image background = empty.RenderFrame(q, std::nullopt, none);
    const Image image = renderer.RenderFrame(q, std::nullopt, none);
    const auto pixel = renderer.Project(renderer.EndEffector(q));
    ASSERT_TRUE(pixel) << "behind the camera at q = " << q_deg.transpose();
    const int column = static_cast<int>(std::floor((*pixel)[0]));
    const int row = static_cast<int>(std::floor((*pixel)[1]));
    ASSERT_GE(column, 0);
    ASSERT_LT(column, settings.width);
    ASSERT_GE(row, 0);
    ASSERT_LT(row, settings.height);
    // The tip (forearm capsule end, r = 2 cm, and the ee site) covers a few pixels around it.
    EXPECT_GT(testing::ColourDistance(image.At(column, row), background.At(column, row)), 40.0)
        << "q = " << q_deg.transpose() << " deg, pixel (" << column << ", " << row << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Views, Projection,
    ::testing::Values(
        View{"Default640x480", 640, 480, CameraView{}, kExperimentPoses},
        View{"Oblique400x300",
             400,
             300,
             CameraView{120.0, -30.0, 2.0, {0.1, -0.1, 0.3}},
             {Vec3(100, 130, 100), Vec3(85, 150, 85), Vec3(120, 145, 80), Vec3(30, 45, 20)}},
        View{"Far320x480",
             320,
             480,
             CameraView{-60.0, -5.0, 2.4, {0.0, 0.0, 0.4}},
             {Vec3(100, 130, 100), Vec3(85, 150, 85), Vec3(120, 145, 80), Vec3(30, 45, 20)}}),
    [](const ::testing::TestParamInfo<View>& info) { return info.param.name; });

}  // namespace
}  // namespace eodbench
