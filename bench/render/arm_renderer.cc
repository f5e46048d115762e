#include "bench/render/arm_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "bench/render/ghost_overlay.h"

namespace eodbench {
namespace {

constexpr int kMinSize = 16;     // px
constexpr int kMaxSize = 4096;   // px
constexpr int kMaxGeoms = 2000;  // the arm ~10 geoms, 6 per extra pose, 2 x 200 path segments
constexpr int kMaxPathSegments = 200;
constexpr double kPathWidth = 0.005;     // m, capsule radius of drawn paths
constexpr double kDash = 0.02;           // m, dash and gap length of dashed paths
constexpr double kMarkerRadius = 0.012;  // m, reference end-effector markers

// The end-effector paths of Fig. 19: the run green, the reference blue.
constexpr float kPathRgba[4] = {0.1f, 0.7f, 0.2f, 1.0f};
constexpr float kReferencePathRgba[4] = {0.15f, 0.35f, 0.95f, 1.0f};

// Whether `ghost` would draw exactly over `solid`: same centre and, unless it is a sphere,
// the same axis (the arm's capsules and cylinders look the same turned about their axis, so
// the base's ghost never shows q1 and is left out).
bool SameLook(const mjvGeom& ghost, const mjvGeom& solid) {
  constexpr float kTolerance = 1e-5f;  // m, and unit-vector components
  for (int k = 0; k < 3; ++k) {
    if (std::abs(ghost.pos[k] - solid.pos[k]) > kTolerance) return false;
    if (ghost.type != mjGEOM_SPHERE &&
        std::abs(ghost.mat[3 * k + 2] - solid.mat[3 * k + 2]) > kTolerance) {
      return false;
    }
  }
  return true;
}

}  // namespace

ModelPtr RenderModelCopy(const mjModel& model, const RenderSettings& settings) {
  if (settings.width < kMinSize || settings.width > kMaxSize || settings.height < kMinSize ||
      settings.height > kMaxSize) {
    throw std::invalid_argument("render size " + std::to_string(settings.width) + "x" +
                                std::to_string(settings.height) + " px: expected each in [" +
                                std::to_string(kMinSize) + ", " + std::to_string(kMaxSize) + "]");
  }
  ModelPtr copy = CopyModel(model);
  copy->vis.global.offwidth = settings.width;
  copy->vis.global.offheight = settings.height;
  for (int g = 0; g < copy->ngeom; ++g) {
    if (copy->geom_type[g] == mjGEOM_PLANE && copy->geom_bodyid[g] == 0) {
      copy->geom_size[3 * g] = 0;  // 0 = infinite when drawn; contacts are off in EOD-3
      copy->geom_size[3 * g + 1] = 0;
    }
  }
  return copy;
}

ArmRenderer::ArmRenderer(const mjModel& model, const RenderSettings& settings)
    : settings_(settings),
      model_(RenderModelCopy(model, settings)),
      data_(MakeData(*model_)),
      extra_(MakeData(*model_)),
      option_(MakeDefaultOption()),
      camera_(MakeFreeCamera(settings.camera)),
      ee_site_(mj_name2id(model_.get(), mjOBJ_SITE, kEndEffectorSite)),
      pixels_(static_cast<size_t>(settings.width) * settings.height * 3) {
  if (ee_site_ < 0) throw std::invalid_argument("render: the model has no site 'ee'");
  gl_ = std::make_unique<OsMesaContext>(settings.width, settings.height);
  scene_ = std::make_unique<Scene>(*model_, kMaxGeoms);
  const int fontscale = settings.height >= 900   ? mjFONTSCALE_200
                        : settings.height >= 600 ? mjFONTSCALE_150
                                                 : mjFONTSCALE_100;
  context_ = std::make_unique<RenderContext>(*model_, fontscale);
}

ArmRenderer::~ArmRenderer() {
  // mjr_freeContext deletes GL objects: it needs this renderer's context current.
  try {
    gl_->MakeCurrent();
  } catch (...) {
    // Nothing useful to do; Mesa frees the objects with the context anyway.
  }
  context_.reset();
}

void ArmRenderer::Pose(mjData& data, const Vec3& q) {
  for (int j = 0; j < kJoints; ++j) data.qpos[model_->jnt_qposadr[j]] = q[j];
  mj_forward(model_.get(), &data);
}

Vec3 ArmRenderer::EndEffector(const Vec3& q) {
  Pose(*extra_, q);
  const mjtNum* p = extra_->site_xpos + 3 * ee_site_;
  return Vec3(p[0], p[1], p[2]);
}

void ArmRenderer::BeginScene(const Vec3& q) {
  gl_->MakeCurrent();
  Pose(*data_, q);
  mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, scene_->get());
  solid_geoms_ = scene_->get()->ngeom;
  overlay_.clear();
}

void ArmRenderer::AddPose(const Vec3& q, float alpha, bool ghost) {
  Pose(*extra_, q);
  mjvScene* scene = scene_->get();
  const int first = scene->ngeom;
  mjv_addGeoms(model_.get(), extra_.get(), &option_, nullptr, mjCAT_DYNAMIC, scene);
  int kept = first;
  for (int i = first; i < scene->ngeom; ++i) {
    mjvGeom geom = scene->geoms[i];
    if (ghost) {
      // A ghost shows where the links should be: no sites, and nothing that would coincide
      // with the solid arm.
      if (geom.objtype == mjOBJ_SITE) continue;
      bool hidden = false;
      for (int j = 0; j < solid_geoms_ && !hidden; ++j) {
        const mjvGeom& solid = scene->geoms[j];
        hidden =
            solid.objtype == geom.objtype && solid.objid == geom.objid && SameLook(geom, solid);
      }
      if (hidden) continue;
    }
    const float own_alpha = geom.rgba[3];  // 0 for the absent payload: keep it invisible
    if (ghost) {
      std::copy(settings_.ghost_rgba.begin(), settings_.ghost_rgba.end(), geom.rgba);
      geom.rgba[3] *= own_alpha > 0 ? 1.0f : 0.0f;
      // Scene geoms of capsules and cylinders are sized (r, r, half-length), spheres (r, r, r).
      const bool round = geom.type == mjGEOM_SPHERE;
      geom.size[0] *= settings_.ghost_radius_scale;
      geom.size[1] *= settings_.ghost_radius_scale;
      geom.size[2] *= round ? settings_.ghost_radius_scale : settings_.ghost_length_scale;
      geom.category = mjCAT_DECOR;
      geom.transparent = geom.rgba[3] < 1.0f;
      geom.segid = -1;
      if (geom.rgba[3] <= 0) continue;
      // Drawn by us after MuJoCo's frame (ghost_overlay.h): one pass, no shadow.
      if (CanOverlay(geom)) {
        overlay_.push_back(geom);
        continue;
      }
    } else {
      geom.rgba[3] = alpha * own_alpha;
    }
    geom.transparent = geom.rgba[3] < 1.0f;
    geom.segid = -1;
    scene->geoms[kept++] = geom;
  }
  scene->ngeom = kept;
}

void ArmRenderer::AddSegment(const Vec3& from, const Vec3& to, const float rgba[4]) {
  mjvScene* scene = scene_->get();
  if (scene->ngeom >= scene->maxgeom || (to - from).norm() <= 0) return;
  mjvGeom& geom = scene->geoms[scene->ngeom++];
  mjv_initGeom(&geom, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(&geom, mjGEOM_CAPSULE, kPathWidth, from[0], from[1], from[2], to[0], to[1],
                    to[2]);
  geom.category = mjCAT_DECOR;
}

void ArmRenderer::AddMarker(const Vec3& at, const float rgba[4]) {
  mjvScene* scene = scene_->get();
  if (scene->ngeom >= scene->maxgeom) return;
  const mjtNum size[3] = {kMarkerRadius, kMarkerRadius, kMarkerRadius};
  const mjtNum pos[3] = {at[0], at[1], at[2]};
  mjvGeom& geom = scene->geoms[scene->ngeom++];
  mjv_initGeom(&geom, mjGEOM_SPHERE, size, pos, nullptr, rgba);
  geom.category = mjCAT_DECOR;
}

void ArmRenderer::AddPath(std::span<const Vec3> path, const float rgba[4], bool dashed) {
  if (path.size() < 2) return;
  const size_t stride =
      std::max<size_t>(1, (path.size() + kMaxPathSegments - 1) / kMaxPathSegments);
  Vec3 from = EndEffector(path.front());
  double length = 0;  // m along the path, for the dash pattern
  for (size_t i = stride;; i += stride) {
    const size_t k = std::min(i, path.size() - 1);
    const Vec3 to = EndEffector(path[k]);
    if (!dashed) {
      AddSegment(from, to, rgba);
    } else {
      // Dash k covers arc lengths [2k, 2k + 1] x kDash; draw its overlap with this segment.
      const double segment = (to - from).norm();
      const double s0 = length;
      const double s1 = length + segment;
      for (long long dash = static_cast<long long>(std::floor(s0 / (2 * kDash)));
           segment > 0 && dash <= static_cast<long long>(std::floor(s1 / (2 * kDash))); ++dash) {
        const double a = std::max(s0, 2 * kDash * dash);
        const double b = std::min(s1, 2 * kDash * dash + kDash);
        if (b - a > 1e-6) {
          AddSegment(from + (to - from) * ((a - s0) / segment),
                     from + (to - from) * ((b - s0) / segment), rgba);
        }
      }
      length += segment;
    }
    from = to;
    if (k == path.size() - 1) break;
  }
}

Image ArmRenderer::Finish(const Caption& caption) {
  mjvScene* scene = scene_->get();
  // Invisible geoms (the absent payload has alpha 0) are dropped rather than drawn as
  // transparent: they would still write depth or shadows.
  int kept = 0;
  for (int i = 0; i < scene->ngeom; ++i) {
    if (scene->geoms[i].rgba[3] > 0) scene->geoms[kept++] = scene->geoms[i];
  }
  scene->ngeom = kept;

  const mjrRect viewport = {0, 0, settings_.width, settings_.height};
  mjr_render(viewport, scene, context_->get());
  DrawOverlayGeoms(overlay_, *scene, viewport);
  if (!caption.lines.empty()) {
    std::string labels, values;
    for (const auto& [label, value] : caption.lines) {
      labels += (labels.empty() ? "" : "\n") + label;
      values += (values.empty() ? "" : "\n") + value;
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(),
                context_->get());
  }
  if (!caption.legend.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, caption.legend.c_str(), nullptr,
                context_->get());
  }
  mjr_readPixels(pixels_.data(), nullptr, viewport, context_->get());

  Image image{settings_.width, settings_.height, std::vector<unsigned char>(pixels_.size())};
  const size_t row_bytes = 3 * static_cast<size_t>(settings_.width);
  for (int row = 0; row < settings_.height; ++row) {
    std::memcpy(&image.rgb[row * row_bytes], &pixels_[(settings_.height - 1 - row) * row_bytes],
                row_bytes);
  }
  return image;
}

Image ArmRenderer::RenderFrame(const Vec3& q, const std::optional<Vec3>& ghost,
                               const Caption& caption) {
  BeginScene(q);
  if (ghost) AddPose(*ghost, 1.0f, true);
  return Finish(caption);
}

Image ArmRenderer::RenderSequence(const PoseSequence& sequence, const Caption& caption) {
  if (sequence.poses.empty()) throw std::invalid_argument("RenderSequence: no poses");
  BeginScene(sequence.poses.back());
  const size_t n = sequence.poses.size();
  for (size_t i = 0; i + 1 < n; ++i) {
    // Earlier instants fainter: from 0.2 up towards solid.
    const float alpha = 0.2f + 0.6f * static_cast<float>(i) / static_cast<float>(n - 1);
    AddPose(sequence.poses[i], alpha, false);
  }
  if (sequence.reference_pose) AddPose(*sequence.reference_pose, 1.0f, true);
  AddPath(sequence.path, kPathRgba, false);
  AddPath(sequence.reference_path, kReferencePathRgba, true);
  for (const Vec3& q : sequence.reference_marks) AddMarker(EndEffector(q), kReferencePathRgba);
  return Finish(caption);
}

std::optional<std::array<double, 2>> ArmRenderer::Project(const Vec3& p) const {
  // mjr_render's projection: glFrustum(center -+ halfwidth, bottom, top, near, far) with
  // halfwidth matched to the viewport's aspect, and a look-at view from the averaged
  // stereo cameras (both equal in mono).
  const mjvScene* scene = scene_->get();
  const mjvGLCamera camera = mjv_averageCamera(&scene->camera[0], &scene->camera[1]);
  Eigen::Vector3d pos, forward, up;
  for (int k = 0; k < 3; ++k) {
    pos[k] = camera.pos[k];
    forward[k] = camera.forward[k];
    up[k] = camera.up[k];
  }
  forward.normalize();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d true_up = right.cross(forward);
  const Eigen::Vector3d d = p - pos;
  const double z = d.dot(forward);
  if (z <= camera.frustum_near) return std::nullopt;
  const double x_near = camera.frustum_near * d.dot(right) / z;
  const double y_near = camera.frustum_near * d.dot(true_up) / z;
  const double half_height = 0.5 * (camera.frustum_top - camera.frustum_bottom);
  const double half_width = half_height * settings_.width / settings_.height;
  const double y_center = 0.5 * (camera.frustum_top + camera.frustum_bottom);
  const double ndc_x = (x_near - camera.frustum_center) / half_width;
  const double ndc_y = (y_near - y_center) / half_height;
  return std::array<double, 2>{0.5 * (ndc_x + 1.0) * settings_.width,
                               (1.0 - 0.5 * (ndc_y + 1.0)) * settings_.height};
}

}  // namespace eodbench
