// eodbench render: off-screen pictures of a run (OSMesa, no display, no GPU).
//
//   frames:   one controller, DIR/frame_00000.png ... at 1/fps s steps, the first at t = 0 and
//             the last at the run's end; the reference pose as a green translucent ghost.
//             --video FILE.mp4 streams the same frames raw to ffmpeg (if it is on PATH), with
//             or without the PNGs (--out).
//   sequence: --sequence t1,t2,... : the arm at those instants in one image (Fig. 19), the
//             end effector's path (green) and its reference path (dashed blue), per controller
//             DIR/<scenario>-<controller>-sequence.png, and with several controllers
//             (--controller a,b,c) also the side-by-side sheet DIR/<scenario>-sequence.png.
// The run is simulated first, exactly as `eodbench run` does; the pictures are drawn from its
// trace afterwards with a separate model copy, so they cannot change its numbers
// (--trace FILE writes the same bytes as `eodbench run --trace FILE`).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/cli/commands.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/output_set.h"
#include "bench/plant/mujoco_model.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "bench/runner/simulation.h"
#include "bench/scenario/scenario.h"

#ifdef EODBENCH_HAVE_RENDER
#include "bench/render/arm_renderer.h"
#include "bench/render/frame_schedule.h"
#include "bench/render/image.h"
#include "bench/render/run_pictures.h"
#include "bench/render/video.h"
#endif

namespace eodbench {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxFps = 240.0;
constexpr size_t kMaxSequencePoses = 50;
constexpr int kSheetGap = 6;  // px of white between the panels of a sheet

struct RenderOptions {
  fs::path scenario;
  std::vector<std::string> controllers;
  std::optional<fs::path> out;
  double fps = 30.0;
  int width = 640;
  int height = 480;
  std::string camera;  // "azimuth,elevation,distance[,x,y,z]"
  std::optional<fs::path> video;
  std::vector<double> sequence;
  std::optional<fs::path> params;
  std::optional<fs::path> voltages;
  std::optional<fs::path> trace;
};

#ifdef EODBENCH_HAVE_RENDER

CameraView ParseCamera(const std::string& text) {
  CameraView view;
  if (text.empty()) return view;
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    try {
      size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("", "--camera",
                       "expected numbers azimuth,elevation,distance[,x,y,z], got '" + text + "'");
    }
  }
  if (values.size() != 3 && values.size() != 6) {
    throw InputError("", "--camera",
                     "expected azimuth,elevation,distance (deg, deg, m) optionally followed by "
                     "the look-at point x,y,z (m), got '" +
                         text + "'");
  }
  for (double v : values) {
    if (!std::isfinite(v))
      throw InputError("", "--camera", "expected finite numbers, got '" + text + "'");
  }
  if (!(values[2] > 0.0)) {
    throw InputError("", "--camera", "expected a distance > 0 m, got " + FormatExact(values[2]));
  }
  view.azimuth = values[0];
  view.elevation = values[1];
  view.distance = values[2];
  if (values.size() == 6) {
    for (int k = 0; k < 3; ++k) view.lookat[k] = values[3 + k];
  }
  return view;
}

void Render(const RenderOptions& options) {
  // Everything is read and checked before anything runs or is written.
  const PreparedScenario prepared = PrepareScenario(options.scenario);
  const Scenario& scenario = prepared.scenario;
  const mjModel& model = *prepared.model;

  const bool sequence_mode = !options.sequence.empty();
  if (options.controllers.empty()) throw InputError("", "--controller", "expected a name");
  if (!sequence_mode && options.controllers.size() != 1) {
    throw InputError("", "--controller",
                     "expected one controller for frames (several only with --sequence), got " +
                         std::to_string(options.controllers.size()));
  }
  if (options.controllers.size() > 1 && (options.params || options.trace)) {
    throw InputError("", options.params ? "--params" : "--trace",
                     "expected a single --controller to go with it");
  }
  if (sequence_mode && options.video) {
    throw InputError("", "--video", "expected frames mode (no --sequence)");
  }
  if (!options.out && !options.video) {
    throw InputError("", "--out",
                     sequence_mode ? "expected a folder for the sequence PNGs"
                                   : "expected a folder for the PNG frames, or --video FILE");
  }
  if (options.video && !IsVideoExtension(options.video->extension().string())) {
    throw InputError("", "--video",
                     std::string("expected a video file name ending in one of ") +
                         kVideoExtensions + " (the container ffmpeg writes), got '" +
                         options.video->string() + "'");
  }
  if (!(options.fps > 0.0 && options.fps <= kMaxFps)) {
    throw InputError("", "--fps",
                     "expected a rate in (0, " + FormatFixed(kMaxFps, 0) + "] frames/s, got " +
                         FormatExact(options.fps));
  }
  RenderSettings settings;
  settings.width = options.width;
  settings.height = options.height;
  for (const auto& [flag, value] :
       {std::pair{"--width", options.width}, {"--height", options.height}}) {
    if (value < 16 || value > 4096) {
      throw InputError("", flag, "expected pixels in [16, 4096], got " + std::to_string(value));
    }
  }
  settings.camera = ParseCamera(options.camera);
  std::vector<double> times = options.sequence;
  std::sort(times.begin(), times.end());
  if (times.size() > kMaxSequencePoses) {
    throw InputError("", "--sequence",
                     "expected at most " + std::to_string(kMaxSequencePoses) + " times, got " +
                         std::to_string(times.size()));
  }
  for (double t : times) {
    if (!(t >= 0.0 && t <= scenario.duration)) {
      throw InputError(scenario.file, "--sequence",
                       "expected times in [0, duration = " + FormatExact(scenario.duration) +
                           "] s, got " + FormatExact(t));
    }
  }
  std::vector<RunPlan> built;
  for (const std::string& name : options.controllers) {
    built.push_back(MakeRunPlan(
        prepared, {.law = name, .params_file = options.params, .voltages_file = options.voltages}));
  }
  std::optional<fs::path> ffmpeg;
  if (options.video) {
    ffmpeg = FindOnPath("ffmpeg");
    if (!ffmpeg && !options.out) {
      throw InputError("", "--video",
                       "ffmpeg is not installed (not on PATH), so no video can be written to " +
                           options.video->string() +
                           " (Debian: apt-get install ffmpeg); --out DIR writes PNG frames");
    }
    if (!ffmpeg) {
      std::cerr << "eodbench render: ffmpeg is not installed (not on PATH): no video will be "
                   "written to "
                << options.video->string()
                << "; the PNG frames will be (Debian: apt-get install ffmpeg)\n";
    }
  }

  // The outputs, by the rule every command follows (OutputSet): none is an input or another
  // output, a FIFO or a device is written into, not replaced; refused here, before anything
  // runs. The video is encoded into a staging folder beside it and put in place with the trace.
  OutputSet outputs;
  for (const auto& input : {std::optional(options.scenario), std::optional(scenario.model),
                            options.params, options.voltages}) {
    if (input) outputs.AddInput(*input);
  }
  std::optional<size_t> trace_out;
  if (options.trace) trace_out = outputs.AddFile(*options.trace, "--trace");
  const bool video_wanted = options.video && ffmpeg;
  if (video_wanted) outputs.AddFile(*options.video, "--video");
  if (options.out) {
    if (sequence_mode) {
      outputs.AddFolder(*options.out, "--out");
    } else {
      outputs.AddFolderOfOutputs(*options.out, "--out", &IsFrameFileName);
    }
  }
  std::vector<size_t> sequence_out;
  if (sequence_mode) {
    for (const RunPlan& controller : built) {
      sequence_out.push_back(outputs.AddFile(
          *options.out / (scenario.name + "-" + controller.name + "-sequence.png"), "--out"));
    }
    if (built.size() > 1) {
      sequence_out.push_back(
          outputs.AddFile(*options.out / (scenario.name + "-sequence.png"), "--out"));
    }
  }

  // Frames are drawn into a staging folder and moved into --out together once the last one is
  // written: an interrupted render leaves the folder's earlier frames as they were.
  std::optional<fs::path> frames_staging;
  size_t frames_written = 0;
  if (options.out && !sequence_mode) frames_staging = outputs.StagingFolder(*options.out);

  ModelPtr render_model = CopyModel(model);
  SetPayloadMass(*render_model, scenario.payload_mass);  // visible in exp3, hidden otherwise
  ArmRenderer renderer(*render_model, settings);
  if (options.out) fs::create_directories(*options.out);

  // When an output is stdout (--video /dev/stdout), stdout holds only it.
  std::ostream& summary = outputs.WritesToStdout() ? std::cerr : std::cout;
  std::vector<Image> panels;
  for (RunPlan& controller : built) {
    const RunResult result = Simulate(scenario, prepared.PlantModel(), *controller.controller);
    if (result.status != RunStatus::kOk) {
      std::cerr << "eodbench render: " << scenario.name << " / " << controller.name << " "
                << RunStatusName(result.status) << " at t = " << result.failure_time << " s ("
                << result.failure_reason << "); drawing up to there\n";
    }
    if (trace_out) outputs.Put(*trace_out, TraceCsv(result.trace, controller.name));
    if (!sequence_mode) {
      const auto start = std::chrono::steady_clock::now();
      std::optional<VideoStream> video;
      if (video_wanted) {
        const fs::path staging = outputs.StagingFolder(
            options.video->has_parent_path() ? options.video->parent_path() : fs::path("."));
        video.emplace(*ffmpeg, staging / options.video->filename(), options.width, options.height,
                      options.fps);
      }
      const size_t frames =
          WriteRunFrames(renderer, result.trace, {scenario.name, controller.name}, options.fps,
                         {.folder = frames_staging, .video = video ? &*video : nullptr});
      frames_written = frames;
      if (video) video->Finish();
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::string where;
      if (options.out) where += " in " + options.out->string();
      if (video) where += (where.empty() ? " to " : " and ") + options.video->string();
      summary << scenario.name << " / " << controller.name << ": " << frames << " frames "
              << options.width << "x" << options.height << where << " ("
              << FormatFixed(frames / seconds, 1) << " frames/s)\n";
    } else {
      Image image = RunSequence(renderer, result.trace, {scenario.name, controller.name}, times);
      outputs.Put(sequence_out[panels.size()], EncodePng(image));
      panels.push_back(std::move(image));
    }
  }
  if (panels.size() > 1) outputs.Put(sequence_out.back(), EncodePng(SideBySide(panels, kSheetGap)));
  if (frames_staging) MoveFramesInto(*frames_staging, *options.out, frames_written);
  outputs.Commit();
  if (sequence_mode) {
    for (const RunPlan& controller : built) {
      summary << (*options.out / (scenario.name + "-" + controller.name + "-sequence.png")).string()
              << "\n";
    }
    if (panels.size() > 1) {
      summary << (*options.out / (scenario.name + "-sequence.png")).string() << "\n";
    }
  }
}

// "; default 165,-28,0.98,-0.025,-0.03,0.39": CameraView's own defaults, so the help
// cannot drift from them.
std::string DefaultCameraHelp() {
  const CameraView view;
  std::string text = "; default " + FormatExact(view.azimuth) + "," + FormatExact(view.elevation) +
                     "," + FormatExact(view.distance);
  for (double x : view.lookat) text += "," + FormatExact(x);
  return text;
}

#else

std::string DefaultCameraHelp() { return ""; }

void Render(const RenderOptions&) {
  throw InputError("", "render",
                   "this eodbench was built without off-screen rendering (OSMesa or lodepng "
                   "not found, or EODBENCH_WITH_RENDER=OFF); install libosmesa6-dev and "
                   "liblodepng-dev and rebuild");
}

#endif  // EODBENCH_HAVE_RENDER

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand(
      "render", "Off-screen PNG frames of a run, or a Fig. 19-style pose sequence (OSMesa)");
  render->add_option("--scenario", options->scenario, "Scenario JSON (scenarios/exp1.json, ...)")
      ->required();
  render
      ->add_option("--controller,--controllers", options->controllers,
                   "Controller name; several (a,b,c) only with --sequence, for a sheet")
      ->required()
      ->delimiter(',');
  render->add_option("--out", options->out,
                     "Folder for the PNGs (frames mode: may be left out with --video)");
  render->add_option("--fps", options->fps, "Frames per second of simulated time")
      ->capture_default_str();
  render->add_option("--width", options->width, "Image width, px")->capture_default_str();
  render->add_option("--height", options->height, "Image height, px")->capture_default_str();
  render->add_option("--camera", options->camera,
                     "Free camera azimuth,elevation,distance (deg, deg, m)[,lookat x,y,z (m)]" +
                         DefaultCameraHelp());
  render->add_option("--video", options->video,
                     "Stream the frames to ffmpeg (on PATH) for this video, e.g. run.mp4 "
                     "(H.264); with --out the PNGs are written too");
  render
      ->add_option("--sequence", options->sequence,
                   "Times t1,t2,... (s): draw the arm at those instants in one image instead "
                   "of frames")
      ->delimiter(',');
  render->add_option("--params", options->params,
                     "JSON file of parameter overrides for the controller: {\"name\": value, ...}");
  render->add_option("--voltages", options->voltages,
                     "CSV t,u1,u2,u3 (s, V) for --controller replay; held between rows");
  render->add_option("--trace", options->trace,
                     "Also write the run's trace CSV (identical to `eodbench run --trace`)");
  render->callback([options] { Render(*options); });
}

}  // namespace eodbench
