#include "bench/render/mujoco_render.h"

#include <stdexcept>

namespace eodbench {

Scene::Scene(const mjModel& model, int maxgeom) {
  mjv_defaultScene(&scene_);
  mjv_makeScene(&model, &scene_, maxgeom);
}

RenderContext::RenderContext(const mjModel& model, int fontscale) {
  mjr_defaultContext(&context_);
  mjr_makeContext(&model, &context_, fontscale);
  if (context_.offFBO == 0) {
    mjr_freeContext(&context_);
    throw std::runtime_error("MuJoCo could not create its offscreen framebuffer (no GL context?)");
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    throw std::runtime_error("MuJoCo could not select its offscreen framebuffer");
  }
}

mjvCamera MakeFreeCamera(const CameraView& view) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  camera.azimuth = view.azimuth;
  camera.elevation = view.elevation;
  camera.distance = view.distance;
  for (int k = 0; k < 3; ++k) camera.lookat[k] = view.lookat[k];
  return camera;
}

mjvOption MakeDefaultOption() {
  mjvOption option;
  mjv_defaultOption(&option);
  return option;
}

}  // namespace eodbench
