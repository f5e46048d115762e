#include "bench/render/ghost_overlay.h"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace eodbench {
namespace {

// A polygon of n sides around a circle of r pixels is off it by r (1 - cos(pi / n)): each geom
// gets the fewest sides that keep that under kOutlineError at its distance (at 640x480: ~14 for
// the links, ~19 for the payload), and a quarter as many latitude bands per half-sphere.
constexpr double kOutlineError = 0.5;  // px
constexpr int kMinSlices = 8;
constexpr int kMaxSlices = 64;
// Lambert shading from a head light: ambient plus diffuse, as a fraction of the geom's colour.
constexpr float kAmbient = 0.45f;
constexpr float kDiffuse = 0.55f;

using Vec3f = std::array<float, 3>;

Vec3f Cross(const Vec3f& a, const Vec3f& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3f Normalized(Vec3f v) {
  const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n > 0) {
    for (float& x : v) x /= n;
  }
  return v;
}

// The camera mjr_render used for `scene` (mono: the average of its two eyes): the same frustum,
// its half-width matched to the viewport, and the same look-at view.
struct View {
  Vec3f eye, forward, toward_viewer;
  double pixels_per_tan = 0;  // viewport pixels per unit of x / depth
};

View LoadSceneCamera(const mjvScene& scene, const mjrRect& viewport) {
  const mjvGLCamera camera = mjv_averageCamera(&scene.camera[0], &scene.camera[1]);
  const double half_width =
      0.5 * viewport.width / viewport.height * (camera.frustum_top - camera.frustum_bottom);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(camera.frustum_center - half_width, camera.frustum_center + half_width,
            camera.frustum_bottom, camera.frustum_top, camera.frustum_near, camera.frustum_far);
  const Vec3f forward = Normalized({camera.forward[0], camera.forward[1], camera.forward[2]});
  const Vec3f side = Normalized(Cross(forward, {camera.up[0], camera.up[1], camera.up[2]}));
  const Vec3f up = Normalized(Cross(side, forward));
  const Vec3f eye = {camera.pos[0], camera.pos[1], camera.pos[2]};
  const auto dot = [](const Vec3f& a, const Vec3f& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  // Column-major: rows side, up, -forward; the eye moved to the origin.
  const GLfloat view[16] = {
      side[0], up[0], -forward[0], 0, side[1],         up[1],         -forward[1],       0,
      side[2], up[2], -forward[2], 0, -dot(side, eye), -dot(up, eye), dot(forward, eye), 1};
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view);
  return {eye,
          forward,
          {-forward[0], -forward[1], -forward[2]},
          viewport.height * camera.frustum_near / (camera.frustum_top - camera.frustum_bottom)};
}

// The sides a circle of radius r (m) at the geom's depth needs (kOutlineError).
int SlicesFor(const mjvGeom& geom, const View& view) {
  double depth = 0;
  for (int k = 0; k < 3; ++k) depth += (geom.pos[k] - view.eye[k]) * view.forward[k];
  const double pixels = geom.size[0] * view.pixels_per_tan / std::max(depth - geom.size[0], 1e-3);
  if (pixels <= kOutlineError) return kMinSlices;
  const int n =
      static_cast<int>(std::ceil(std::numbers::pi / std::acos(1.0 - kOutlineError / pixels)));
  return std::clamp(n, kMinSlices, kMaxSlices);
}

// One geom as triangles: a capsule (radius size[0], half-length size[2] along its z) or a
// sphere, as latitude rings from the bottom pole to the top one, counter-clockwise seen from
// outside (MuJoCo culls back faces).
void DrawRounded(const mjvGeom& geom, const View& view) {
  const int slices = SlicesFor(geom, view);
  const int bands = std::max(2, slices / 4);
  const Vec3f& toward_viewer = view.toward_viewer;
  const float r = geom.size[0];
  const float h = geom.type == mjGEOM_CAPSULE ? geom.size[2] : 0.0f;
  struct Ring {
    float z, rho, nz, nrho;  // local height and radius, and the normal's z and radial parts
  };
  std::vector<Ring> rings;
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i <= bands; ++i) {
      if (half == 1 && i == 0 && h == 0) continue;  // a sphere's equator once
      const float phi =
          static_cast<float>(std::numbers::pi) / 2 *
          (half == 0 ? -1.0f + static_cast<float>(i) / bands : static_cast<float>(i) / bands);
      rings.push_back({(half == 0 ? -h : h) + r * std::sin(phi), r * std::cos(phi), std::sin(phi),
                       std::cos(phi)});
    }
  }
  const float* m = geom.mat;  // row-major: world = m local
  const float alpha = 1.0f - (1.0f - geom.rgba[3]) * (1.0f - geom.rgba[3]);
  auto vertex = [&](const Ring& ring, int slice) {
    const float theta = 2 * static_cast<float>(std::numbers::pi) * slice / slices;
    const Vec3f local = {ring.rho * std::cos(theta), ring.rho * std::sin(theta), ring.z};
    const Vec3f normal_local = {ring.nrho * std::cos(theta), ring.nrho * std::sin(theta), ring.nz};
    Vec3f world, normal;
    for (int k = 0; k < 3; ++k) {
      world[k] =
          geom.pos[k] + m[3 * k] * local[0] + m[3 * k + 1] * local[1] + m[3 * k + 2] * local[2];
      normal[k] = m[3 * k] * normal_local[0] + m[3 * k + 1] * normal_local[1] +
                  m[3 * k + 2] * normal_local[2];
    }
    const float lambert =
        std::max(0.0f, normal[0] * toward_viewer[0] + normal[1] * toward_viewer[1] +
                           normal[2] * toward_viewer[2]);
    const float shade = kAmbient + kDiffuse * lambert;
    glColor4f(geom.rgba[0] * shade, geom.rgba[1] * shade, geom.rgba[2] * shade, alpha);
    glVertex3f(world[0], world[1], world[2]);
  };
  glBegin(GL_TRIANGLES);
  for (size_t i = 0; i + 1 < rings.size(); ++i) {
    for (int j = 0; j < slices; ++j) {
      vertex(rings[i], j);
      vertex(rings[i], j + 1);
      vertex(rings[i + 1], j + 1);
      vertex(rings[i], j);
      vertex(rings[i + 1], j + 1);
      vertex(rings[i + 1], j);
    }
  }
  glEnd();
}

}  // namespace

bool CanOverlay(const mjvGeom& geom) {
  return geom.type == mjGEOM_CAPSULE || geom.type == mjGEOM_SPHERE;
}

void DrawOverlayGeoms(std::span<const mjvGeom> geoms, const mjvScene& scene,
                      const mjrRect& viewport) {
  if (geoms.empty()) return;
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glViewport(viewport.left, viewport.bottom, viewport.width, viewport.height);
  const View view = LoadSceneCamera(scene, viewport);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_FOG);
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_STENCIL_TEST);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (const mjvGeom& geom : geoms) DrawRounded(geom, view);
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glPopAttrib();
}

}  // namespace eodbench
