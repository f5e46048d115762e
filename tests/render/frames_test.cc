// Frames of a run: valid PNGs of the requested size and count, first at t = 0, last at the end,
// not blank, the payload drawn only when the scenario has one, and the ghost at the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "bench/io/format.h"
#include "bench/render/arm_renderer.h"
#include "bench/render/frame_schedule.h"
#include "bench/render/image.h"
#include "bench/render/run_pictures.h"
#include "tests/render/render_test_support.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::DistinctColours;
using testing::FreshFolder;

TEST(FrameTimes, FirstAtZeroLastAtTheEnd) {
  const std::vector<double> exp2 = FrameTimes(20.0, 30.0);
  ASSERT_EQ(exp2.size(), 601u);
  EXPECT_EQ(exp2.front(), 0.0);
  EXPECT_EQ(exp2.back(), 20.0);
  EXPECT_DOUBLE_EQ(exp2[1], 1.0 / 30.0);

  // An end off the grid gets its own last frame.
  const std::vector<double> odd = FrameTimes(1.05, 10.0);
  ASSERT_EQ(odd.size(), 12u);
  EXPECT_DOUBLE_EQ(odd[10], 1.0);
  EXPECT_EQ(odd.back(), 1.05);

  EXPECT_EQ(FrameTimes(0.0, 30.0), std::vector<double>{0.0});
  EXPECT_THROW(FrameTimes(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(FrameTimes(-1.0, 30.0), std::invalid_argument);
}

TEST(FrameTimes, NearestRowAndFileNames) {
  Trace trace;
  trace.t = {0.0, 0.001, 0.002, 0.003};
  EXPECT_EQ(NearestRow(trace, -1.0), 0u);
  EXPECT_EQ(NearestRow(trace, 0.0014), 1u);
  EXPECT_EQ(NearestRow(trace, 0.0016), 2u);
  EXPECT_EQ(NearestRow(trace, 9.0), 3u);
  EXPECT_EQ(FrameFileName(0), "frame_00000.png");
  EXPECT_EQ(FrameFileName(1234), "frame_01234.png");
}

// A sequence's caption says how far the tool is from where its reference puts it: a yaw error
// of dq1 moves it along a chord 2 r sin(dq1 / 2) of its circle about the base (r its distance
// from the vertical axis), which the text gives in mm.
TEST(RunSequence, TheToolOffsetIsTheChordOfAYawError) {
  const Scenario scenario = testing::ShortScenario(1.0);
  const ModelPtr model = LoadModel(scenario.model);
  ArmRenderer renderer(*model, testing::Sized(64, 48));
  Trace trace;
  const Vec3 reference(1.48, 2.0, 1.92);  // rad: about exp3's third step's target
  trace.t = {0.0, 0.25};
  trace.qd = {reference, reference};
  Vec3 off = reference;
  off[0] += 3.0 * M_PI / 180.0;
  trace.q = {reference, off};
  EXPECT_EQ(ToolOffsetText(renderer, trace, 0), "0.0 mm at 0.00 s");
  const Vec3 tool = renderer.EndEffector(reference);
  const double chord_mm = 2000.0 * std::hypot(tool[0], tool[1]) * std::sin(1.5 * M_PI / 180.0);
  EXPECT_GT(chord_mm, 10.0);  // a visible distance: the arm reaches out
  EXPECT_EQ(ToolOffsetText(renderer, trace, 1), FormatFixed(chord_mm, 1) + " mm at 0.25 s");
}

TEST(RunFrames, ValidPngsOfTheRequestedSizeAndCountAndNotBlank) {
  const Scenario scenario = testing::ShortScenario(1.0);
  const ModelPtr model = LoadModel(scenario.model);
  const RunResult run = testing::RunReplay(scenario, *model);
  ASSERT_EQ(run.status, RunStatus::kOk);

  ArmRenderer renderer(*model, testing::Sized(320, 240));
  const fs::path dir = FreshFolder("frames");
  WritePng(dir / "frame_00042.png", Image{16, 16, std::vector<unsigned char>(16 * 16 * 3, 0)});

  const size_t frames =
      WriteRunFrames(renderer, run.trace, {"short", "replay"}, 10.0, {.folder = dir});
  EXPECT_EQ(frames, 11u);  // t = 0, 0.1, ..., 1.0 s

  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  std::set<std::string> expected;
  for (size_t i = 0; i < frames; ++i) expected.insert(FrameFileName(i));
  EXPECT_EQ(names, expected) << "the stale frame_00042.png must be gone, and no temporaries left";

  std::vector<Image> images;
  for (size_t i = 0; i < frames; ++i) {
    images.push_back(ReadPng(dir / FrameFileName(i)));
    const Image& image = images.back();
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 240);
    EXPECT_GT(DistinctColours(image), 200u) << FrameFileName(i) << " looks blank";
  }
  // The arm moves under 12 V: the first and last frames differ in many pixels.
  size_t changed = 0;
  for (size_t i = 0; i < images.front().rgb.size(); ++i) {
    changed += images.front().rgb[i] != images.back().rgb[i];
  }
  EXPECT_GT(changed, 1000u);
  fs::remove_all(dir);
}

TEST(RunFrames, ThePayloadIsDrawnOnlyWhenTheScenarioHasOne) {
  const ModelPtr plain = LoadModel(testing::ModelPath());
  ModelPtr loaded = CopyModel(*plain);
  SetPayloadMass(*loaded, 10.0);
  ModelPtr absent = CopyModel(*plain);
  SetPayloadMass(*absent, 0.0);
  const Vec3 q(1.75, 2.27, 1.75);  // exp2's first reference, rad

  const Caption none;
  ArmRenderer with(*loaded, RenderSettings{});
  const Image with_image = with.RenderFrame(q, std::nullopt, none);
  // The payload's centre is at the end effector; the sphere (r = 5 cm) is red.
  const auto pixel = with.Project(with.EndEffector(q));
  ASSERT_TRUE(pixel);
  const int column = static_cast<int>((*pixel)[0]);
  const int row = static_cast<int>((*pixel)[1]);
  ArmRenderer without(*absent, RenderSettings{});
  const Image without_image = without.RenderFrame(q, std::nullopt, none);

  // Just beside the end effector, off the forearm and its tip: payload or background.
  const unsigned char* red = with_image.At(column, row - 12);
  const unsigned char* bare = without_image.At(column, row - 12);
  EXPECT_GT(red[0], 2 * red[1]) << "expected the red payload";
  EXPECT_GT(red[0], 2 * red[2]);
  EXPECT_LT(bare[0], 2 * bare[1] + 10) << "expected no payload";
}

TEST(RunFrames, TheGhostIsGreenAtTheReferenceCastsNoShadowAndIsAHaloOnTheArm) {
  const ModelPtr model = LoadModel(testing::ModelPath());
  const Vec3 q(1.75, 2.27, 1.75);  // exp2's first reference, rad
  const Vec3 reference = q + Vec3(0.0, -0.5, 0.6);
  const Caption none;
  ArmRenderer renderer(*model, RenderSettings{});
  const Image alone = renderer.RenderFrame(q, std::nullopt, none);
  const Image on_reference = renderer.RenderFrame(q, q, none);
  const Image ghosted = renderer.RenderFrame(q, reference, none);
  // The reference end effector, away from the arm: the ghost's green (with its payload).
  const auto tip = renderer.Project(renderer.EndEffector(reference));
  ASSERT_TRUE(tip);
  const int column = static_cast<int>((*tip)[0]);
  const int row = static_cast<int>((*tip)[1]);
  const unsigned char* green = ghosted.At(column, row);
  const unsigned char* floor = alone.At(column, row);
  EXPECT_GT(green[1], green[0] + 20) << "expected the ghost's green at the reference tip";
  EXPECT_GT(green[1], green[2] + 20);
  EXPECT_GT(testing::ColourDistance(green, floor), 20) << "the same pixel without a ghost";
  // The ghost casts no shadow: no pixel gets darker in every channel, as a shadow on the floor
  // does (blending green over the floor or the arm leaves the green channel within ~50).
  size_t shadowed = 0;
  for (size_t i = 0; i < alone.rgb.size(); i += 3) {
    int drop = 255;
    for (int c = 0; c < 3; ++c) drop = std::min(drop, alone.rgb[i + c] - ghosted.rgb[i + c]);
    shadowed += drop > 80;
  }
  EXPECT_EQ(shadowed, 0u) << "pixels in the ghost's shadow";
  // On its reference the arm looks the same with or without the ghost, but for the halo.
  EXPECT_NE(on_reference.rgb, alone.rgb);
  size_t changed = 0;
  for (size_t i = 0; i < alone.rgb.size(); i += 3) {
    changed += testing::ColourDistance(&alone.rgb[i], &on_reference.rgb[i]) > 8;
  }
  EXPECT_LT(changed, alone.rgb.size() / 3 / 10) << "more than the halo changed";
}

}  // namespace
}  // namespace eodbench
