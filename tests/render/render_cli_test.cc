// `eodbench render` as a user meets it: frames, sequences and sheets on disk, the same trace
// as `eodbench run`, exit 2 and nothing written for bad input, a clear word about ffmpeg.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "bench/render/frame_schedule.h"
#include "bench/render/image.h"
#include "bench/render/video.h"
#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"
#include "tests/render/process_support.h"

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

// A frame file numbered past anything size_t holds is past this run's last frame too: it is
// removed like any stale frame, not a crash in the number's parsing.
TEST_F(RenderCli, AFrameNumberTooLargeForSizeTIsAStaleFrame) {
  fs::create_directories(dir_ / "out");
  const fs::path huge = testing::WriteText(dir_ / "out" / "frame_99999999999999999999.png", "x");
  const Outcome r = Eodbench("render --scenario " + scenario_ + " --controller replay --fps 2 " +
                             "--width 64 --height 48 --out " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(huge));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "frame_00002.png"));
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
      {"--controller replay --video x", "--video"},  // no extension: ffmpeg needs one
  };
  for (const auto& [arguments, named] : cases) {
    const Outcome r = Eodbench(base + arguments);
    EXPECT_EQ(r.code, 2) << arguments << ": " << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << arguments << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << arguments;
  }
  const Outcome nowhere = Eodbench("render --scenario " + scenario_ + " --controller replay");
  EXPECT_EQ(nowhere.code, 2) << nowhere.output;
  EXPECT_NE(nowhere.output.find("--out"), std::string::npos) << nowhere.output;
}

// Frames of ShortScenario-like runs: 1 s at 5 frames/s is t = 0, 0.2, ..., 1: six frames.
constexpr int kVideoFrames = 6;
constexpr int kVideoWidth = 64;
constexpr int kVideoHeight = 48;

TEST_F(RenderCli, WithoutFfmpegItSaysSoAndWritesTheFramesOrNothing) {
  // A PATH with no ffmpeg on it, whatever this machine has installed.
  fs::create_directories(dir_ / "empty-bin");
  const testing::PathPrepended path(dir_ / "empty-bin", /*only=*/true);
  const fs::path video = dir_ / "videos" / "run.mp4";
  const std::string base = "render --scenario " + scenario_ +
                           " --controller replay --fps 5 --width 64 --height 48 --video " +
                           video.string();
  const Outcome frames = Eodbench(base + " --out " + (dir_ / "out").string());
  ASSERT_EQ(frames.code, 0) << frames.output;
  EXPECT_NE(frames.output.find("ffmpeg is not installed"), std::string::npos) << frames.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "frame_00005.png"));
  EXPECT_FALSE(fs::exists(dir_ / "videos"));

  // A video was all that was asked for: bad input, nothing written.
  fs::remove_all(dir_ / "out");
  const Outcome alone = Eodbench(base);
  EXPECT_EQ(alone.code, 2) << alone.output;
  EXPECT_NE(alone.output.find("--video"), std::string::npos) << alone.output;
  EXPECT_NE(alone.output.find("ffmpeg is not installed"), std::string::npos) << alone.output;
  EXPECT_FALSE(fs::exists(dir_ / "videos"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(RenderCli, VideoStreamsRawFramesToFfmpegsStdinAndIsRenamedIntoPlace) {
  // A stand-in ffmpeg first on PATH: records its arguments and every byte on its stdin, then
  // writes its last argument (the output).
  const fs::path bin = dir_ / "bin";
  testing::WriteScript(bin / "ffmpeg",
                       "for last; do :; done\n"
                       "echo \"$@\" > '" +
                           (dir_ / "args.txt").string() +
                           "'\n"
                           "cat > '" +
                           (dir_ / "stdin.raw").string() +
                           "'\n"
                           "printf fake > \"$last\"\n");
  const testing::PathPrepended path(bin);
  const fs::path video = dir_ / "videos" / "run.mp4";
  const Outcome r = Eodbench("render --scenario " + scenario_ + " --controller replay --fps 5 " +
                             "--width 64 --height 48 --out " + (dir_ / "out").string() +
                             " --video " + video.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Read(video), "fake");
  const std::string arguments = Read(dir_ / "args.txt");
  EXPECT_NE(arguments.find("-f rawvideo -pix_fmt rgb24 -s 64x48 -framerate 5 -i - "),
            std::string::npos)
      << arguments;
  // ffmpeg writes a temporary in a staging folder beside the video (bench/io/output_set.h).
  EXPECT_NE(arguments.find("yuv420p -y " + (dir_ / "videos" / ".eodbench-tmp-").string()),
            std::string::npos)
      << arguments;
  EXPECT_NE(arguments.find("/.run.partial-"), std::string::npos) << arguments;
  EXPECT_EQ(arguments.find("frame_"), std::string::npos) << "no PNG goes to ffmpeg: " << arguments;

  // Exactly the frames, in order: the bytes on ffmpeg's stdin are the PNGs' pixels.
  const std::string raw = Read(dir_ / "stdin.raw");
  ASSERT_EQ(raw.size(), static_cast<size_t>(kVideoFrames) * kVideoWidth * kVideoHeight * 3);
  for (int i = 0; i < kVideoFrames; ++i) {
    const Image png = ReadPng(dir_ / "out" / FrameFileName(i));
    ASSERT_EQ(png.rgb.size(), raw.size() / kVideoFrames);
    EXPECT_EQ(0, std::memcmp(png.rgb.data(), raw.data() + i * png.rgb.size(), png.rgb.size()))
        << "frame " << i;
  }
  // ffmpeg wrote a temporary beside the video; only the video is left.
  EXPECT_EQ(testing::Names(dir_ / "videos"), std::set<std::string>{"run.mp4"});
}

TEST_F(RenderCli, VideoAloneNeedsNoFramesFolder) {
  const fs::path bin = dir_ / "bin";
  testing::WriteScript(bin / "ffmpeg",
                       "for last; do :; done\n"
                       "wc -c > \"$last\"\n");
  const testing::PathPrepended path(bin);
  const fs::path video = dir_ / "run.mkv";
  const Outcome r =
      Eodbench("render --scenario " + scenario_ +
               " --controller replay --fps 5 --width 64 --height 48 --video " + video.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(std::stoul(Read(video)), static_cast<size_t>(kVideoFrames) * 64 * 48 * 3);
  EXPECT_EQ(testing::Names(dir_), (std::set<std::string>{"bin", "run.mkv", "short.json"}));
}

TEST_F(RenderCli, AFailingFfmpegIsReportedAndLeavesNoVideo) {
  const fs::path bin = dir_ / "bin";
  // Reads a little, writes a partial output, then fails: as ffmpeg does on a bad codec.
  testing::WriteScript(bin / "ffmpeg",
                       "for last; do :; done\n"
                       "head -c 1000 > /dev/null\n"
                       "printf partial > \"$last\"\n"
                       "echo 'stand-in: no such encoder' >&2\n"
                       "exit 3\n");
  const testing::PathPrepended path(bin);
  fs::create_directories(dir_ / "videos");
  testing::WriteText(dir_ / "videos" / "run.mp4", "the old video");
  const Outcome r = Eodbench("render --scenario " + scenario_ +
                             " --controller replay --fps 5 --width 64 --height 48 --video " +
                             (dir_ / "videos" / "run.mp4").string());
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("ffmpeg failed (exit status 3)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no such encoder"), std::string::npos) << "ffmpeg's own word";
  EXPECT_EQ(Read(dir_ / "videos" / "run.mp4"), "the old video");
  EXPECT_EQ(testing::Names(dir_ / "videos"), std::set<std::string>{"run.mp4"});
}

TEST_F(RenderCli, CtrlCDuringAVideoLeavesNoPartialFile) {
  // The stand-in writes its output, says so, and then stops reading: eodbench is stuck writing
  // frames when the signal comes, with ffmpeg's partial file on disk.
  const fs::path bin = dir_ / "bin";
  const fs::path started = dir_ / "started";
  testing::WriteScript(bin / "ffmpeg",
                       "for last; do :; done\n"
                       "printf partial > \"$last\"\n"
                       ": > '" +
                           started.string() +
                           "'\n"
                           "exec sleep 60\n");
  const testing::PathPrepended path(bin);
  fs::create_directories(dir_ / "videos");
  testing::Process render({build_paths::EodbenchBinary(), "render", "--scenario", scenario_,
                           "--controller", "replay", "--fps", "30", "--width", "64", "--height",
                           "48", "--video", (dir_ / "videos" / "run.mp4").string()});
  ASSERT_TRUE(testing::WaitFor(started)) << "the stand-in ffmpeg never started";
  // The staging folder beside the video, holding ffmpeg's partial file.
  const std::set<std::string> during = testing::Names(dir_ / "videos");
  ASSERT_EQ(during.size(), 1u);
  EXPECT_EQ(during.begin()->rfind(".eodbench-tmp-", 0), 0u) << *during.begin();
  const std::set<std::string> staged = testing::Names(dir_ / "videos" / *during.begin());
  ASSERT_EQ(staged.size(), 1u);
  EXPECT_EQ(staged.begin()->rfind(".run.partial-", 0), 0u) << *staged.begin();
  const int status = render.Interrupt();
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << "wait status " << status;
  EXPECT_TRUE(testing::Names(dir_ / "videos").empty())
      << "left: " << *testing::Names(dir_ / "videos").begin();
}

// Frames are drawn into a staging folder and moved into --out only once all are written: a
// render interrupted half-way leaves the earlier render's frames exactly as they were (no set
// with holes, no mix of two renders), and no staging folder behind.
TEST_F(RenderCli, CtrlCDuringFramesLeavesTheEarlierFramesAsTheyWere) {
  const fs::path out = dir_ / "out";
  const Outcome first =
      Eodbench("render --scenario " + scenario_ +
               " --controller replay --fps 3 --width 64 --height 48 --out " + out.string());
  ASSERT_EQ(first.code, 0) << first.output;
  std::map<std::string, std::string> before;
  for (const std::string& name : testing::Names(out)) before[name] = Read(out / name);
  ASSERT_EQ(before.size(), 4u);  // 0, 1/3, 2/3 and 1 s

  testing::Process render({build_paths::EodbenchBinary(), "render", "--scenario", scenario_,
                           "--controller", "replay", "--fps", "240", "--width", "640", "--height",
                           "480", "--out", out.string()});
  // Wait until the new render has drawn a few frames (into its staging folder; a render that
  // wrote into --out directly would show them there).
  bool drawing = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!drawing && std::chrono::steady_clock::now() < deadline) {
    size_t frames = 0;
    for (const std::string& name : testing::Names(out)) {
      if (fs::is_directory(out / name)) {
        frames += testing::Names(out / name).size();
      } else if (name.rfind("frame_", 0) == 0) {
        ++frames;
      }
    }
    drawing = frames >= before.size() + 3;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(drawing) << "the render never staged a frame";
  const int status = render.Interrupt();
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT)
      << "the render ended before the signal (wait status " << status << ")";
  std::map<std::string, std::string> after;
  for (const std::string& name : testing::Names(out)) after[name] = Read(out / name);
  EXPECT_EQ(after, before);
}

// render follows the output rule of every command (bench/io/output_set.h), --video included:
// no output is an input or another output (by name, or by device and inode through a link),
// a FIFO is written into rather than replaced, and --video must name a video container. Each
// refusal is exit 2 before anything runs: the stand-in ffmpeg never starts.
TEST_F(RenderCli, OutputsFollowTheOneOutputRuleVideoIncluded) {
  const fs::path bin = dir_ / "bin";
  const fs::path started = dir_ / "ffmpeg-started";
  testing::WriteScript(bin / "ffmpeg", "for last; do :; done\n: > '" + started.string() +
                                           "'\ncat > /dev/null\nprintf fake > \"$last\"\n");
  const testing::PathPrepended path(bin);
  const std::string scenario_text = Read(scenario_);
  const fs::path params = testing::WriteText(dir_ / "params.json", "{}\n");
  const std::string render =
      "render --scenario " + scenario_ + " --fps 5 --width 64 --height 48 --controller ";
  const auto refused = [&](const std::string& arguments, const std::string& said) {
    const Outcome r = Eodbench(render + arguments);
    EXPECT_EQ(r.code, 2) << arguments << ": " << r.output;
    EXPECT_NE(r.output.find(said), std::string::npos) << arguments << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(started)) << arguments << ": ffmpeg ran";
    EXPECT_EQ(Read(scenario_), scenario_text) << arguments;
    EXPECT_EQ(Read(params), "{}\n") << arguments;
  };
  // The inputs themselves (by extension first), and through a link with a video's name.
  refused("replay --video " + scenario_, "expected a video file name ending in one of .mp4");
  refused("pid --params " + params.string() + " --video " + params.string(), "--video");
  fs::create_symlink(scenario_, dir_ / "scenario.mp4");
  refused("replay --video " + (dir_ / "scenario.mp4").string(), "is also an input of this command");
  fs::create_hard_link(params, dir_ / "params.mkv");
  refused("pid --params " + params.string() + " --video " + (dir_ / "params.mkv").string(),
          "is also an input of this command");
  // Another output.
  refused(
      "replay --trace " + (dir_ / "run.mp4").string() + " --video " + (dir_ / "run.mp4").string(),
      "is also the output of --trace");
  EXPECT_FALSE(fs::exists(dir_ / "run.mp4"));
  // The frames of --out over an input, or over another output.
  fs::create_directories(dir_ / "out");
  const fs::path framed = dir_ / "out" / "frame_00000.png";
  fs::copy_file(scenario_, framed);
  {
    const Outcome r = Eodbench("render --scenario " + framed.string() +
                               " --controller replay --fps 5 --width 64 --height 48 --out " +
                               (dir_ / "out").string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("writes or removes in its folder"), std::string::npos) << r.output;
    EXPECT_EQ(Read(framed), scenario_text);
  }
  fs::remove(framed);
  fs::create_hard_link(scenario_, dir_ / "out" / "frame_00003.png");
  refused("replay --out " + (dir_ / "out").string(), "writes or removes in its folder");
  fs::remove(dir_ / "out" / "frame_00003.png");
  refused("replay --out " + (dir_ / "out").string() + " --trace " +
              (dir_ / "out" / "frame_00001.png").string(),
          "writes or removes in its folder");

  // A FIFO is written into: its reader gets the video, and the FIFO stays a FIFO.
  const fs::path fifo = dir_ / "pipe.mp4";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const fs::path got = dir_ / "got";
  const Outcome r =
      testing::Shell("(/usr/bin/timeout 60 cat '" + fifo.string() + "' > '" + got.string() +
                     "' &) ; /usr/bin/timeout -k 5 120 " + build_paths::EodbenchBinary() + " " +
                     render + "replay --video " + fifo.string() + " 2>&1 < /dev/null; sleep 0.2");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(Read(got), "fake");
}

TEST_F(RenderCli, RealFfmpegMakesAVideoOfEveryFrame) {
  const auto ffmpeg = FindOnPath("ffmpeg");
  if (!ffmpeg) GTEST_SKIP() << "ffmpeg is not installed (Debian: apt-get install ffmpeg)";
  const fs::path video = dir_ / "run.mp4";
  const Outcome r =
      Eodbench("render --scenario " + scenario_ +
               " --controller replay --fps 5 --width 64 --height 48 --video " + video.string());
  ASSERT_EQ(r.code, 0) << r.output;
  // Decoded back to raw RGB: every frame is there, at the size drawn.
  const testing::Outcome decoded =
      testing::Shell(ffmpeg->string() + " -v error -i " + video.string() +
                     " -f rawvideo -pix_fmt rgb24 - | wc -c");
  ASSERT_EQ(decoded.code, 0) << decoded.output;
  EXPECT_EQ(std::stoul(decoded.output), static_cast<size_t>(kVideoFrames) * 64 * 48 * 3);
  EXPECT_EQ(testing::Names(dir_), (std::set<std::string>{"run.mp4", "short.json"}));
}

}  // namespace
}  // namespace eodbench
