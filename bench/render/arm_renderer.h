#ifndef EODBENCH_BENCH_RENDER_ARM_RENDERER_H_
#define EODBENCH_BENCH_RENDER_ARM_RENDERER_H_

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bench/plant/mujoco_model.h"
#include "bench/render/image.h"
#include "bench/render/mujoco_render.h"
#include "bench/render/osmesa_context.h"
#include "controllers/common/types.h"

namespace eodbench {

struct RenderSettings {
  int width = 640;   // px
  int height = 480;  // px
  CameraView camera;
  // The reference pose's "ghost": every moving geom of the arm in this colour, a little fatter
  // than the arm so that, when the arm is on its reference, the ghost is a halo around it
  // rather than a surface fighting the arm's for the same depth.
  std::array<float, 4> ghost_rgba = {0.25f, 0.85f, 0.35f, 0.3f};  // alpha: as if blended twice
  float ghost_radius_scale = 1.25f;                               // on radii
  float ghost_length_scale = 1.04f;  // on half-lengths of capsules and cylinders
};

// Text drawn top left as two columns (label, value), and an optional line bottom left.
struct Caption {
  std::vector<std::pair<std::string, std::string>> lines;
  std::string legend;
};

// A Fig. 19-style picture: the arm at several instants in one image.
struct PoseSequence {
  std::vector<Vec3> poses;             // rad, in time order; opacity rises to solid at the last
  std::vector<Vec3> path;              // rad, joint angles along the run: the end effector's path
  std::vector<Vec3> reference_path;    // rad, the reference's end-effector path (dashed)
  std::vector<Vec3> reference_marks;   // rad, reference poses whose end effector gets a dot
  std::optional<Vec3> reference_pose;  // rad, a ghost at the reference (e.g. its final pose)
};

// The copy of `model` an ArmRenderer draws: the offscreen framebuffer set to the settings'
// size and world-body planes (the floor) drawn unbounded. Visual fields only.
// @throws std::invalid_argument for a size outside [16, 4096] px.
ModelPtr RenderModelCopy(const mjModel& model, const RenderSettings& settings);

// Draws the arm off-screen. Rendering only reads joint angles: it poses its own mjData with
// mj_forward and never touches a simulation's model or data, so it cannot change a run.
//
// The renderer keeps RenderModelCopy(model) (payload mass already set by the caller with
// SetPayloadMass, which hides the payload geom when it is absent): a framebuffer of exactly
// the frame's size renders ~40% faster than the model's 1280x960, and the unbounded floor
// keeps its edge out of every frame.
//
// Not thread-safe; one renderer per thread. Each Render* call makes its own GL context
// current, so several renderers may live in one thread.
class ArmRenderer {
 public:
  // @throws std::invalid_argument for a size outside [16, 4096] px, std::runtime_error if
  //   OSMesa or MuJoCo's renderer cannot be set up.
  ArmRenderer(const mjModel& model, const RenderSettings& settings);
  ~ArmRenderer();
  ArmRenderer(const ArmRenderer&) = delete;
  ArmRenderer& operator=(const ArmRenderer&) = delete;

  // The arm at q (rad) and, if given, a translucent ghost at the reference pose `ghost`.
  Image RenderFrame(const Vec3& q, const std::optional<Vec3>& ghost, const Caption& caption);

  Image RenderSequence(const PoseSequence& sequence, const Caption& caption);

  // Where the world point `p` (m) appears in the last rendered image: (column from the left,
  // row from the top) in pixels, pixel centres at +0.5; nullopt if it is behind the near plane.
  std::optional<std::array<double, 2>> Project(const Vec3& p) const;

  // The world position (m) of the end-effector site at joint angles q (rad).
  Vec3 EndEffector(const Vec3& q);

  const RenderSettings& settings() const { return settings_; }

 private:
  void Pose(mjData& data, const Vec3& q);
  void BeginScene(const Vec3& q);
  // adds the moving geoms at q; alpha multiplies theirs. A ghost takes ghost_rgba and the
  // ghost scales, and leaves out sites and geoms that would look the same as the solid arm's;
  // its capsules and spheres are drawn after MuJoCo's frame (ghost_overlay.h: one pass, no
  // shadow), anything else as scene geoms.
  void AddPose(const Vec3& q, float alpha, bool ghost);
  // the end effector's path along joint-space `path` (rad), as thin capsules
  void AddPath(std::span<const Vec3> path, const float rgba[4], bool dashed);
  void AddSegment(const Vec3& from, const Vec3& to, const float rgba[4]);
  void AddMarker(const Vec3& at, const float rgba[4]);
  Image Finish(const Caption& caption);

  RenderSettings settings_;
  ModelPtr model_;
  DataPtr data_;   // the arm drawn solid
  DataPtr extra_;  // ghosts and sequence poses
  std::unique_ptr<OsMesaContext> gl_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<RenderContext> context_;  // destroyed first, with gl_ current
  mjvOption option_;
  mjvCamera camera_;
  int ee_site_;
  int solid_geoms_ = 0;                // scene geoms of the solid arm (and world), the first ones
  std::vector<mjvGeom> overlay_;       // the ghost's geoms drawn over MuJoCo's frame
  std::vector<unsigned char> pixels_;  // bottom-up rows from mjr_readPixels
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_ARM_RENDERER_H_
