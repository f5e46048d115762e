#ifndef EODBENCH_BENCH_RENDER_MUJOCO_RENDER_H_
#define EODBENCH_BENCH_RENDER_MUJOCO_RENDER_H_

#include <mujoco/mujoco.h>

namespace eodbench {

// Owners of MuJoCo's visualisation objects. mjvScene is plain memory; mjrContext holds GL
// objects (textures, the offscreen framebuffer, fonts), so a RenderContext must be built and
// destroyed while the GL context it was made in is current.

// An abstract scene with room for `maxgeom` geoms.
class Scene {
 public:
  Scene(const mjModel& model, int maxgeom);
  ~Scene() { mjv_freeScene(&scene_); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  mjvScene* get() { return &scene_; }
  const mjvScene* get() const { return &scene_; }

 private:
  mjvScene scene_;
};

// The GL side: uploads the model's meshes, textures and fonts and makes the offscreen
// framebuffer (model.vis.global.offwidth x offheight, model.vis.quality.offsamples), then
// selects it for drawing. `fontscale` is an mjtFontScale.
class RenderContext {
 public:
  RenderContext(const mjModel& model, int fontscale);
  ~RenderContext() { mjr_freeContext(&context_); }
  RenderContext(const RenderContext&) = delete;
  RenderContext& operator=(const RenderContext&) = delete;

  mjrContext* get() { return &context_; }
  const mjrContext* get() const { return &context_; }

 private:
  mjrContext context_;
};

// Where the free camera looks from, as in MuJoCo's viewer.
struct CameraView {
  double azimuth = 35.0;                // deg, of the viewing direction about +z from +x
  double elevation = -12.0;             // deg, negative looks down
  double distance = 1.5;                // m, from lookat
  double lookat[3] = {0.0, 0.0, 0.35};  // m, world point at the image centre
};

mjvCamera MakeFreeCamera(const CameraView& view);
mjvOption MakeDefaultOption();

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_MUJOCO_RENDER_H_
