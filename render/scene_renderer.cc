#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace robosim::render {

namespace {
constexpr int kMaxGeoms = 6000;  // the overlays: path and trace capsules, markers
constexpr int kMaxLineSegments = 60;  // per polyline; longer ones are subsampled (each geom costs ~0.5 ms in llvmpipe)
}  // namespace

SceneRenderer::SceneRenderer(const mjModel* m, int width, int height, int multisamples)
    : width_(width), height_(height), gl_(width, height), model_copy_(mj_copyModel(nullptr, m)) {
  // The offscreen framebuffer takes its size from the model's visual settings.
  model_copy_->vis.global.offwidth = width;
  model_copy_->vis.global.offheight = height;
  // Multisampling is most of a frame's cost in llvmpipe (2 samples: 65 ms of a 1280 x 720 frame of
  // rp_task_frame_fl, 26 ms without; measured), so a draft does without it.
  if (multisamples >= 0) model_copy_->vis.quality.offsamples = multisamples;
  d_.reset(mj_makeData(model_copy_.get()));
  mjv_defaultScene(&scn_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  // Room for the model's own geoms (each geom, site, tendon and body frame may add one) on top of
  // the overlays' budget: a model of thousands of geoms is drawn whole, with its path and trace.
  const mjModel* mc = model_copy_.get();
  mjv_makeScene(mc, &scn_, kMaxGeoms + 2 * (mc->ngeom + mc->nsite + mc->ntendon + mc->nbody));
  // HUD text sized to the image: 150 % at 720 p, smaller below, so that it never hides the robot.
  const int font = height >= 640 ? mjFONTSCALE_150 : height >= 400 ? mjFONTSCALE_100 : mjFONTSCALE_50;
  mjr_makeContext(model_copy_.get(), &con_, font);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
    throw std::runtime_error("MuJoCo: offscreen framebuffer unavailable in this OpenGL context");
  }
  opt_.frame = mjFRAME_NONE;
  flipped_.resize(static_cast<size_t>(width) * height * 3);
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void SceneRenderer::frame(const std::vector<Eigen::Vector3d>& points, View view, double azimuth_deg) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-0.5), hi = Eigen::Vector3d::Constant(0.5);
  if (!points.empty()) {
    lo = hi = points.front();
    for (const auto& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  // Small robots (the NAO arm spans 0.2 m) get a tight frame; a floor of 5 cm keeps a
  // single point or a flat set from collapsing the view.
  const Eigen::Vector3d centre = (lo + hi) / 2, extent = (hi - lo).cwiseMax(0.05);
  const double aspect = static_cast<double>(width_) / height_;
  const double half_fovy = 0.5 * model_copy_->vis.global.fovy * M_PI / 180.0;
  cam_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam_.lookat[i] = centre[i];
  if (view == View::kTopDown) {
    // Looking straight down with world +y up in the image and +x to the right.
    const double half = 0.5 * std::max(extent.y(), extent.x() / aspect) * 1.25;
    cam_.azimuth = 90;
    cam_.elevation = -90;
    cam_.distance = half / std::tan(half_fovy) + extent.z();
  } else if (view == View::kFront) {
    // Looking along +y (a little from above) with +x to the right and +z up.
    const double half = 0.5 * std::max(extent.z(), extent.x() / aspect) * 1.2;
    cam_.azimuth = 90;
    cam_.elevation = -12;
    cam_.distance = half / std::tan(half_fovy) + extent.y();
  } else if (view == View::kObliqueLeft) {
    const double half = 0.5 * extent.norm() * 1.1;
    cam_.azimuth = 240;
    cam_.elevation = -20;
    cam_.distance = half / std::tan(half_fovy);
  } else {
    const double half = 0.5 * extent.norm() * 1.1;
    cam_.azimuth = 135;
    cam_.elevation = -25;
    cam_.distance = half / std::tan(half_fovy);
  }
  if (std::isfinite(azimuth_deg) && (view == View::kOblique || view == View::kObliqueLeft)) cam_.azimuth = azimuth_deg;
  // The skybox costs a fifth of a frame in llvmpipe (65 -> 53 ms at 1280 x 720, measured); where the
  // floor fills the whole view it cannot be seen, and the frame is the same without it.
  scn_.flags[mjRND_SKYBOX] = floorFillsView(aspect, half_fovy) ? 0 : 1;
}

SceneRenderer::CameraAxes SceneRenderer::cameraAxes() const {
  const double az = cam_.azimuth * M_PI / 180, el = cam_.elevation * M_PI / 180;
  // MuJoCo's free camera: looking along `forward` from lookat - distance forward, `up` in the image.
  CameraAxes c;
  c.forward = Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  c.up = Eigen::Vector3d(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  c.right = c.forward.cross(c.up);
  c.eye = Eigen::Vector3d(cam_.lookat[0], cam_.lookat[1], cam_.lookat[2]) - cam_.distance * c.forward;
  return c;
}

bool SceneRenderer::inView(const Eigen::Vector3d& centre, double radius) const {
  const CameraAxes c = cameraAxes();
  const double t = std::tan(0.5 * model_copy_->vis.global.fovy * M_PI / 180.0), aspect = static_cast<double>(width_) / height_;
  const Eigen::Vector3d v = centre - c.eye;
  const double depth = v.dot(c.forward);
  if (depth <= radius) return false;
  // The sphere's image lies inside when its centre's, widened by the radius over the depth, does.
  const double x = v.dot(c.right) / (depth * t * aspect), y = v.dot(c.up) / (depth * t);
  const double rx = radius / (depth * t * aspect), ry = radius / (depth * t);
  return std::abs(x) + rx <= 1 && std::abs(y) + ry <= 1;
}

void SceneRenderer::geomSpheres(const double* qpos, std::vector<std::pair<Eigen::Vector3d, double>>& out) {
  mjModel* m = model_copy_.get();
  mjData* d = d_.get();
  if (m->nq > 0) std::memcpy(d->qpos, qpos, sizeof(mjtNum) * m->nq);
  mj_kinematics(m, d);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_rgba[4 * g + 3] <= 0 || m->geom_group[g] > 2) continue;
    out.emplace_back(Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]), m->geom_rbound[g]);
  }
}

bool SceneRenderer::floorFillsView(double aspect, double half_fovy) const {
  const mjModel* m = model_copy_.get();
  const CameraAxes c = cameraAxes();
  const Eigen::Vector3d &forward = c.forward, &up = c.up, &right = c.right, &eye = c.eye;
  const double t = std::tan(half_fovy);
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const Eigen::Vector3d ray = forward + t * (sx * aspect * right + sy * up);
      bool covered = false;
      // An axis-aligned plane of the world body, opaque, below the camera, whose rectangle the ray meets.
      for (int g = 0; g < m->ngeom && !covered; ++g) {
        if (m->geom_type[g] != mjGEOM_PLANE || m->geom_bodyid[g] != 0 || m->geom_rgba[4 * g + 3] < 1) continue;
        const mjtNum* quat = m->geom_quat + 4 * g;
        if (std::abs(quat[0]) < 1 - 1e-12) continue;
        const mjtNum* p = m->geom_pos + 3 * g;
        if (!(ray.z() < 0 && eye.z() > p[2])) continue;
        const Eigen::Vector3d hit = eye + (p[2] - eye.z()) / ray.z() * ray;
        const double hx = m->geom_size[3 * g], hy = m->geom_size[3 * g + 1];  // 0: infinite
        covered = (hx <= 0 || std::abs(hit.x() - p[0]) <= hx) && (hy <= 0 || std::abs(hit.y() - p[1]) <= hy);
      }
      if (!covered) return false;
    }
  }
  return true;
}

void SceneRenderer::addLine(const Polyline& line) {
  const size_t n = line.points_W.size();
  if (n < 2) return;
  const size_t stride = std::max<size_t>(1, (n - 1 + kMaxLineSegments - 1) / kMaxLineSegments);
  size_t prev = 0;
  for (size_t i = stride; prev + 1 < n; i += stride) {
    const size_t cur = std::min(i, n - 1);
    if (scn_.ngeom >= scn_.maxgeom) return;
    mjvGeom* g = scn_.geoms + scn_.ngeom;
    mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, line.rgba.data());
    const auto& a = line.points_W[prev];
    const auto& b = line.points_W[cur];
    mjv_makeConnector(g, mjGEOM_CAPSULE, line.width_m, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    g->category = mjCAT_DECOR;
    g->emission = 0.4f;
    scn_.ngeom++;
    prev = cur;
  }
}

void SceneRenderer::render(const double* qpos, const std::vector<Polyline>& lines, const std::vector<Marker>& markers,
                           const std::string& hud_labels, const std::string& hud_values, const std::string& caption,
                           std::vector<unsigned char>& rgb) {
  mjModel* m = model_copy_.get();
  mjData* d = d_.get();
  if (m->nq > 0) std::memcpy(d->qpos, qpos, sizeof(mjtNum) * m->nq);  // a welded robot (nq = 0) has no qpos at all
  mj_forward(m, d);
  mjv_updateScene(m, d, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  for (const auto& line : lines) addLine(line);
  for (const auto& mk : markers) {
    if (scn_.ngeom >= scn_.maxgeom) break;
    mjvGeom* g = scn_.geoms + scn_.ngeom;
    const mjtNum size[3] = {mk.radius_m, mk.radius_m, mk.radius_m};
    const mjtNum pos[3] = {mk.p_W.x(), mk.p_W.y(), mk.p_W.z()};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, mk.rgba.data());
    g->category = mjCAT_DECOR;
    g->emission = 0.4f;
    scn_.ngeom++;
  }
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scn_, &con_);
  if (!hud_labels.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, hud_labels.c_str(), hud_values.c_str(), &con_);
  if (!caption.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, caption.c_str(), nullptr, &con_);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &con_);
  // mjr_readPixels returns the bottom row first.
  rgb.resize(flipped_.size());
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(rgb.data() + y * row, flipped_.data() + (height_ - 1 - y) * row, row);
  }
}

}  // namespace robosim::render
