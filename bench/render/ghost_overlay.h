#ifndef EODBENCH_BENCH_RENDER_GHOST_OVERLAY_H_
#define EODBENCH_BENCH_RENDER_GHOST_OVERLAY_H_

#include <mujoco/mujoco.h>

#include <span>

namespace eodbench {

// The reference ghost, drawn by us over a frame mjr_render has just drawn, instead of by
// MuJoCo as scene geoms. MuJoCo 2.2 draws every scene geom into its shadow map (categories
// aside), so a translucent ghost cast a solid shadow, and it draws each transparent geom twice
// (front to back, then back to front) at the model's tessellation: on a software rasterizer
// the ghost's three geoms cost 10-15 % of a frame. Here each is one blended pass of a mesh
// just fine enough for its size on screen (its outline within half a pixel of a true circle),
// depth-tested against the frame MuJoCo drew (the arm and the floor hide it where they are in
// front) without writing depth, shaded by a head light, and casting no shadow.

// Whether DrawOverlayGeoms can draw `geom` (capsules and spheres; other types go to MuJoCo).
bool CanOverlay(const mjvGeom& geom);

// Draws `geoms` (CanOverlay) into the current GL context's bound framebuffer with the camera
// `scene` was rendered with, for the viewport `viewport`. Each geom's rgba[3] is the opacity
// MuJoCo's two passes would have given it: it is blended once with 1 - (1 - a)^2. GL state
// is saved and restored around it.
void DrawOverlayGeoms(std::span<const mjvGeom> geoms, const mjvScene& scene,
                      const mjrRect& viewport);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RENDER_GHOST_OVERLAY_H_
