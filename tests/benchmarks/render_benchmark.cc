// Frames per second of `eodbench render`'s frame pipeline against a bare MuJoCo render loop of
// the same model and the same frames, in the same process and run, printed as a ratio
// (goal >= 0.95).
//
//   bare:    per frame, pose the arm (mj_forward), mjv_updateScene + mjr_render +
//            mjr_readPixels, nothing else (MuJoCo's record.cc without its file)
//   render:  WriteRunFrames, what the verb does per frame: pose two mjData with mj_forward,
//            the scene, the reference ghost over it (ghost_overlay.h), caption overlays, read
//            back, flip, then PNG encode and atomic file write on the PngQueue's workers (at
//            idle priority; the GL thread helps only when they fall behind)
// Both draw the same arm poses at 640x480 through the same RenderModelCopy (same framebuffer
// size and multisampling, same floor), so the ratio is the cost of what eodbench adds. More,
// for the why:
//   draw:    the same frames drawn (ghost and captions) and read back, with nothing written:
//            what drawing more than the bare loop costs, apart from the files; and the same
//            without the ghost, and without the captions
//   video:   WriteRunFrames streaming to ffmpeg (if on PATH), what `render --video` does,
//            ffmpeg's start, H.264 encoding and finish included
// Two estimates of each ratio: the medians of Google Benchmark repetitions (6 s each,
// interleaved at random), and then --pairs=N (default 20) passes of the 31 frames timed in
// pairs, bare and candidate back to back, whose ratios have their median and quartiles
// printed. On a shared 2-vCPU VM the repetitions' medians wander by +-5 % from one run to
// the next; the paired ratios, which cancel slow changes in the machine's speed, by +-2 %.
#include <cstdio>

#ifdef EODBENCH_HAVE_RENDER

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/plant/mujoco_model.h"
#include "bench/render/arm_renderer.h"
#include "bench/render/frame_schedule.h"
#include "bench/render/image.h"
#include "bench/render/mujoco_render.h"
#include "bench/render/osmesa_context.h"
#include "bench/render/run_pictures.h"
#include "bench/render/video.h"
#include "bench/runner/simulation.h"

namespace eodbench {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kFps = 30.0;
constexpr double kTraceSeconds = 1.0;  // 31 frames per benchmark iteration

const char* const kBare = "BM_BareLoop";
const char* const kRender = "BM_RenderFrames";
const char* const kDraw = "BM_DrawFrames";
const char* const kVideo = "BM_RenderVideo";

ModelPtr Plant() {
  ModelPtr model = LoadModel(std::filesystem::path(EODBENCH_SOURCE_DIR) / "models" / "eod3.xml");
  SetPayloadMass(*model, 10.0);  // exp3's: one more geom to draw
  return model;
}

RenderSettings Settings() {
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  return settings;
}

// A moving arm and a reference a little ahead of it, at 1 ms rows like a run's.
Trace SweepTrace() {
  Trace trace;
  for (int k = 0; k <= static_cast<int>(kTraceSeconds * 1000); ++k) {
    const double t = k * 1e-3;
    const Vec3 qd(1.75 + 0.3 * std::sin(t), 2.3 - 0.2 * t, 1.75 + 0.2 * std::cos(2 * t));
    trace.t.push_back(t);
    trace.qd.push_back(qd);
    trace.q.push_back(qd - Vec3(0.05, 0.04, -0.03) * std::exp(-t));
  }
  return trace;
}

const Caption& FrameCaption() {
  static const Caption caption{{{"scenario", "exp3"}, {"controller", "bench"}, {"t", "0.00 s"}},
                               "green ghost: reference"};
  return caption;
}

// Each loop draws the trace's frames once per Pass() and returns how many.
class BareLoop {
 public:
  BareLoop()
      : plant_(Plant()),
        model_(RenderModelCopy(*plant_, Settings())),
        data_(MakeData(*model_)),
        trace_(SweepTrace()),
        times_(FrameTimes(trace_.t.back(), kFps)),
        gl_(kWidth, kHeight),
        scene_(*model_, 2000),
        context_(*model_, mjFONTSCALE_100),
        option_(MakeDefaultOption()),
        camera_(MakeFreeCamera(CameraView{})),
        rgb_(3 * kWidth * kHeight) {}
  ~BareLoop() { gl_.MakeCurrent(); }  // RenderContext frees GL objects: its context current

  size_t Pass() {
    gl_.MakeCurrent();
    const mjrRect viewport = {0, 0, kWidth, kHeight};
    for (double t : times_) {
      // The arm where the other loops draw it: the same poses cover the same pixels.
      const Vec3& q = trace_.q[NearestRow(trace_, t)];
      for (int j = 0; j < kJoints; ++j) data_->qpos[model_->jnt_qposadr[j]] = q[j];
      mj_forward(model_.get(), data_.get());
      mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL,
                      scene_.get());
      mjr_render(viewport, scene_.get(), context_.get());
      mjr_readPixels(rgb_.data(), nullptr, viewport, context_.get());
      benchmark::DoNotOptimize(rgb_.data());
    }
    return times_.size();
  }

 private:
  ModelPtr plant_, model_;
  DataPtr data_;
  Trace trace_;
  std::vector<double> times_;
  OsMesaContext gl_;
  Scene scene_;
  RenderContext context_;
  mjvOption option_;
  mjvCamera camera_;
  std::vector<unsigned char> rgb_;
};

// RenderFrame on every frame, nothing written; the ghost and the captions optional.
class DrawLoop {
 public:
  DrawLoop(bool ghost, bool captions)
      : plant_(Plant()),
        renderer_(*plant_, Settings()),
        trace_(SweepTrace()),
        times_(FrameTimes(trace_.t.back(), kFps)),
        ghost_(ghost),
        caption_(captions ? FrameCaption() : Caption{}) {}

  size_t Pass() {
    for (double t : times_) {
      const size_t row = NearestRow(trace_, t);
      const Image image = renderer_.RenderFrame(
          trace_.q[row], ghost_ ? std::optional<Vec3>(trace_.qd[row]) : std::nullopt, caption_);
      benchmark::DoNotOptimize(image.rgb.data());
    }
    return times_.size();
  }

 private:
  ModelPtr plant_;
  ArmRenderer renderer_;
  Trace trace_;
  std::vector<double> times_;
  bool ghost_;
  Caption caption_;
};

// WriteRunFrames into a folder (PNGs) or into ffmpeg (video): what `eodbench render` does.
class RenderLoop {
 public:
  explicit RenderLoop(std::optional<std::filesystem::path> ffmpeg = std::nullopt)
      : plant_(Plant()),
        renderer_(*plant_, Settings()),
        trace_(SweepTrace()),
        ffmpeg_(std::move(ffmpeg)),
        out_(std::filesystem::temp_directory_path() /
             ("eodbench_render_benchmark_" + std::to_string(getpid()) + (ffmpeg_ ? ".mp4" : ""))) {}
  ~RenderLoop() {
    std::error_code ignored;
    std::filesystem::remove_all(out_, ignored);
  }

  size_t Pass() {
    if (!ffmpeg_)
      return WriteRunFrames(renderer_, trace_, {"exp3", "bench"}, kFps, {.folder = out_});
    VideoStream video(*ffmpeg_, out_, kWidth, kHeight, kFps);
    const size_t frames =
        WriteRunFrames(renderer_, trace_, {"exp3", "bench"}, kFps, {.video = &video});
    video.Finish();
    return frames;
  }

 private:
  ModelPtr plant_;
  ArmRenderer renderer_;
  Trace trace_;
  std::optional<std::filesystem::path> ffmpeg_;
  std::filesystem::path out_;
};

template <typename Loop>
void RunLoop(benchmark::State& state, Loop& loop) {
  size_t frames = 0;
  for (auto _ : state) frames += loop.Pass();
  state.SetItemsProcessed(static_cast<int64_t>(frames));
}

void BM_BareLoop(benchmark::State& state) {
  BareLoop loop;
  RunLoop(state, loop);
}

void BM_RenderFrames(benchmark::State& state) {
  RenderLoop loop;
  RunLoop(state, loop);
}

void BM_DrawFrames(benchmark::State& state) {
  DrawLoop loop(true, true);
  RunLoop(state, loop);
}

void BM_RenderVideo(benchmark::State& state) {
  const auto ffmpeg = FindOnPath("ffmpeg");
  if (!ffmpeg) {
    state.SkipWithError("ffmpeg is not on PATH");
    return;
  }
  RenderLoop loop(*ffmpeg);
  RunLoop(state, loop);
}

// Quartiles of a candidate's frames/s over the bare loop's, from passes timed in pairs
// (bare then candidate, or the other way round, alternately): both passes of a pair see the
// same load from the rest of the machine, which the medians of separate repetitions do not.
struct PairedRatio {
  double q1, median, q3;
};

template <typename Candidate>
PairedRatio MeasurePaired(BareLoop& bare, Candidate& candidate, int pairs) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](auto&& pass) {
    const auto t0 = Clock::now();
    pass();
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  bare.Pass();  // warm both up: first passes compile shaders and fault pages in
  candidate.Pass();
  std::vector<double> ratios;
  for (int i = 0; i < pairs; ++i) {
    double t_bare = 0, t_candidate = 0;
    if (i % 2 == 0) {
      t_bare = seconds([&] { bare.Pass(); });
      t_candidate = seconds([&] { candidate.Pass(); });
    } else {
      t_candidate = seconds([&] { candidate.Pass(); });
      t_bare = seconds([&] { bare.Pass(); });
    }
    ratios.push_back(t_bare / t_candidate);  // same frames: the frames/s ratio
  }
  std::sort(ratios.begin(), ratios.end());
  auto quantile = [&](double p) {  // type 7, as everywhere in eodbench
    const double h = (ratios.size() - 1) * p;
    const size_t lo = static_cast<size_t>(std::floor(h));
    const size_t hi = std::min(lo + 1, ratios.size() - 1);
    return ratios[lo] + (h - lo) * (ratios[hi] - ratios[lo]);
  };
  return {quantile(0.25), quantile(0.5), quantile(0.75)};
}

BENCHMARK(BM_BareLoop)->Unit(benchmark::kMillisecond)->MinTime(6.0)->UseRealTime();
BENCHMARK(BM_RenderFrames)->Unit(benchmark::kMillisecond)->MinTime(6.0)->UseRealTime();
BENCHMARK(BM_DrawFrames)->Unit(benchmark::kMillisecond)->MinTime(6.0)->UseRealTime();
BENCHMARK(BM_RenderVideo)->Unit(benchmark::kMillisecond)->MinTime(6.0)->UseRealTime();

// Console output as usual; keeps each repetition's frames/s for the ratio.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration) continue;
      const auto rate = run.counters.find("items_per_second");
      if (rate == run.counters.end()) continue;
      const std::string name = run.benchmark_name();
      for (const char* base : {kBare, kRender, kDraw, kVideo}) {
        if (name.rfind(base, 0) == 0) fps_[base].push_back(rate->second.value);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  double Median(const char* name) const {
    const auto it = fps_.find(name);
    if (it == fps_.end() || it->second.empty()) return NAN;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  }

 private:
  std::map<std::string, std::vector<double>> fps_;
};

}  // namespace
}  // namespace eodbench

int main(int argc, char** argv) {
  // Defaults that make the ratio meaningful; flags given on the command line come later
  // and win. --pairs=N (ours, default 20; 0 leaves the paired ratios out) is taken out first.
  int pairs = 20;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--pairs=", 0) == 0) {
      pairs = std::atoi(arg.c_str() + 8);
    } else {
      args.push_back(argv[i]);
    }
  }
  char interleave[] = "--benchmark_enable_random_interleaving=true";
  char repetitions[] = "--benchmark_repetitions=6";
  args.insert(args.begin() + 1, {interleave, repetitions});
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  eodbench::InstallMujocoHandlers();
  eodbench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const double bare = reporter.Median(eodbench::kBare);
  const double render = reporter.Median(eodbench::kRender);
  const double draw = reporter.Median(eodbench::kDraw);
  const double video = reporter.Median(eodbench::kVideo);
  std::printf("\n%dx%d frames/s (median of repetitions): bare loop %.2f, eodbench render %.2f\n",
              eodbench::kWidth, eodbench::kHeight, bare, render);
  std::printf("render / bare FPS ratio (medians): %.3f (goal >= 0.95)\n", render / bare);
  std::printf("  drawing alone (ghost, captions, no files) / bare: %.3f\n", draw / bare);
  if (std::isnan(video)) {
    std::printf("  render --video / bare: not measured (ffmpeg is not on PATH)\n");
  } else {
    std::printf("  render --video (raw frames to ffmpeg, H.264) / bare: %.3f\n", video / bare);
  }
  if (pairs <= 0) return 0;

  std::printf(
      "\nframes/s over the bare loop's, %d passes of %d frames timed in pairs: median "
      "[quartiles]\n",
      pairs, static_cast<int>(eodbench::kTraceSeconds * eodbench::kFps) + 1);
  auto print = [](const char* what, const eodbench::PairedRatio& r, const char* goal) {
    std::printf("  %-52s %.3f [%.3f, %.3f]%s\n", what, r.median, r.q1, r.q3, goal);
    std::fflush(stdout);
  };
  eodbench::BareLoop bare_loop;
  {
    eodbench::RenderLoop loop;
    print("render (PNG files)", eodbench::MeasurePaired(bare_loop, loop, pairs), "  goal >= 0.95");
  }
  {
    eodbench::DrawLoop loop(true, true);
    print("drawing alone (ghost, captions, no files)",
          eodbench::MeasurePaired(bare_loop, loop, pairs), "");
  }
  {
    eodbench::DrawLoop loop(false, true);
    print("drawing without the ghost", eodbench::MeasurePaired(bare_loop, loop, pairs), "");
  }
  {
    eodbench::DrawLoop loop(true, false);
    print("drawing without the captions", eodbench::MeasurePaired(bare_loop, loop, pairs), "");
  }
  if (const auto ffmpeg = eodbench::FindOnPath("ffmpeg")) {
    eodbench::RenderLoop loop(*ffmpeg);
    print("render --video (raw frames to ffmpeg, H.264)",
          eodbench::MeasurePaired(bare_loop, loop, pairs), "");
  }
  return 0;
}

#else

int main() {
  std::puts("render_benchmark: built without off-screen rendering (EODBENCH_HAVE_RENDER unset)");
  return 0;
}

#endif  // EODBENCH_HAVE_RENDER
