// `eodbench render` as a user meets it: frames, sequences and sheets on disk, the same trace
// as `eodbench run`, exit 2 and nothing written for bad input, a clear word about ffmpeg.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bench/render/image.h"
#include "bench/render/video.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::Outcome;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchFolder(std::string("render_cli_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    scenario_ = testing::WriteText(
                    dir_ / "short.json",
                    testing::ScenarioWith("\"voltages\": [[0, 12, 12, -12], [0.5, -6, 3, 12]]"))
                    .string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Read(const fs::path& path) const {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  fs::path dir_;
  std::string scenario_;
};

TEST_F(RenderCli, FramesOfTheRequestedSizeAndCount) {
  const Outcome r = Eodbench("render --scenario " + scenario_ + " --controller replay --fps 4 " +
                             "--width 200 --height 150 --out " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 5u);  // t = 0, 0.25, 0.5, 0.75, 1 s
  const Image last = ReadPng(dir_ / "out" / "frame_00004.png");
  EXPECT_EQ(last.width, 200);
  EXPECT_EQ(last.height, 150);
}

TEST_F(RenderCli, TraceIsByteForByteTheRunCommands) {
  const Outcome run = Eodbench("run --scenario " + scenario_ + " --controller replay --trace " +
                               (dir_ / "run.csv").string());
  ASSERT_EQ(run.code, 0) << run.output;
  const Outcome render =
      Eodbench("render --scenario " + scenario_ + " --controller replay --fps 2 " +
               "--width 64 --height 48 --out " + (dir_ / "out").string() + " --trace " +
               (dir_ / "render.csv").string());
  ASSERT_EQ(render.code, 0) << render.output;
  const std::string a = Read(dir_ / "run.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, Read(dir_ / "render.csv"));
}

TEST_F(RenderCli, SequencePerControllerAndASideBySideSheet) {
  const Outcome r =
      Eodbench("render --scenario " + scenario_ + " --controller replay,pid " +
               "--sequence 1,0,0.5 --width 240 --height 180 --out " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const Image replay = ReadPng(dir_ / "out" / "short-replay-sequence.png");
  const Image pid = ReadPng(dir_ / "out" / "short-pid-sequence.png");
  const Image sheet = ReadPng(dir_ / "out" / "short-sequence.png");
  EXPECT_EQ(replay.width, 240);
  EXPECT_EQ(pid.height, 180);
  EXPECT_EQ(sheet.height, 180);
  EXPECT_GT(sheet.width, 2 * 240);
  EXPECT_LT(sheet.width, 2 * 240 + 20);
}

TEST_F(RenderCli, BadInputIsExitTwoNamingTheFlagAndWritesNothing) {
  const std::string base =
      "render --scenario " + scenario_ + " --out " + (dir_ / "out").string() + " ";
  const std::pair<std::string, std::string> cases[] = {
      {"--controller replay --camera 1,2", "--camera"},
      {"--controller replay --camera 30,-10,0", "--camera"},
      {"--controller replay --sequence 0,5", "--sequence"},
      {"--controller replay --width 8", "--width"},
      {"--controller replay --fps 0", "--fps"},
      {"--controller replay,pid", "--controller"},
      {"--controller nope", "nope"},
      {"--controller replay --sequence 0.5 --video x.mp4", "--video"},
  };
  for (const auto& [arguments, named] : cases) {
    const Outcome r = Eodbench(base + arguments);
    EXPECT_EQ(r.code, 2) << arguments << ": " << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << arguments << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << arguments;
  }
}

TEST_F(RenderCli, VideoNeedsFfmpegAndSaysSoWhenItIsMissing) {
  const fs::path video = dir_ / "run.mp4";
  const Outcome r = Eodbench("render --scenario " + scenario_ + " --controller replay --fps 5 " +
                             "--width 64 --height 48 --out " + (dir_ / "out").string() +
                             " --video " + video.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "frame_00005.png"));
  if (FindOnPath("ffmpeg")) {
    EXPECT_GT(fs::file_size(video), 0u) << r.output;
  } else {
    EXPECT_NE(r.output.find("ffmpeg is not installed"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(video));
  }
}

TEST_F(RenderCli, VideoIsHandedToFfmpegAndRenamedIntoPlace) {
  // A stand-in ffmpeg first on PATH: records its arguments and writes its last one.
  const fs::path bin = dir_ / "bin";
  fs::create_directories(bin);
  testing::WriteText(bin / "ffmpeg", "#!/bin/sh\nfor last; do :; done\necho \"$@\" > \"" +
                                         (dir_ / "ffmpeg-args.txt").string() +
                                         "\"\nprintf fake > \"$last\"\n");
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (bin.string() + ":" + path).c_str(), 1);
  const fs::path video = dir_ / "videos" / "run.mp4";
  const Outcome r = Eodbench("render --scenario " + scenario_ + " --controller replay --fps 5 " +
                             "--width 64 --height 48 --out " + (dir_ / "out").string() +
                             " --video " + video.string());
  setenv("PATH", path.c_str(), 1);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Read(video), "fake");
  const std::string arguments = Read(dir_ / "ffmpeg-args.txt");
  EXPECT_NE(arguments.find("-framerate 5 "), std::string::npos) << arguments;
  EXPECT_NE(arguments.find((dir_ / "out" / "frame_%05d.png").string()), std::string::npos)
      << arguments;
  EXPECT_NE(arguments.find("yuv420p"), std::string::npos) << arguments;
  // ffmpeg wrote a temporary beside the video; only the video is left.
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "videos"))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 1u);
}

}  // namespace
}  // namespace eodbench
