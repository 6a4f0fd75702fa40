#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace robosim::render {

namespace {
constexpr int kMaxGeoms = 6000;  // the overlays: path and trace capsules, markers
constexpr int kMaxLineSegments = 60;  // per polyline; longer ones are subsampled (each geom costs ~0.5 ms in llvmpipe)
constexpr double kMinRadiusPx = 2.5;   // the thinnest link or line, in pixels of a 720-row image
constexpr double kFloorReach = 6;      // the farthest a floor grows to fill the view [camera distances]
constexpr double kOutlinePx = 0.3;     // how far a round geom's polygon may lie inside its circle [px]
constexpr int kMinSlices = 12, kMinStacks = 6;
}  // namespace

SceneRenderer::SceneRenderer(const mjModel* m, int width, int height, int multisamples)
    : width_(width), height_(height), gl_(width, height), model_copy_(mj_copyModel(nullptr, m)) {
  // The offscreen framebuffer takes its size from the model's visual settings.
  model_copy_->vis.global.offwidth = width;
  model_copy_->vis.global.offheight = height;
  // Multisampling is half a frame's cost in llvmpipe (2 samples: 32 ms a 1280 x 720 frame of
  // rp_task_frame_fl, 18 ms without; bench_closed_loop --frames-only), so a draft does without it.
  if (multisamples >= 0) model_copy_->vis.quality.offsamples = multisamples;
  model_slices_ = model_copy_->vis.quality.numslices;
  model_stacks_ = model_copy_->vis.quality.numstacks;
  d_.reset(mj_makeData(model_copy_.get()));
  mjv_defaultScene(&scn_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  // Room for the model's own geoms (each geom, site, tendon and body frame may add one) on top of
  // the overlays' budget: a model of thousands of geoms is drawn whole, with its path and trace.
  const mjModel* mc = model_copy_.get();
  mjv_makeScene(mc, &scn_, kMaxGeoms + 2 * (mc->ngeom + mc->nsite + mc->ntendon + mc->nbody));
  opt_.frame = mjFRAME_NONE;
  flipped_.resize(static_cast<size_t>(width) * height * 3);
  // The GL context (meshes, the floor, textures, fonts) is made at the first render(), once the
  // camera is known: the floor is sized to the view and round geoms tessellated for their size in it.
}

SceneRenderer::~SceneRenderer() {
  freeContext();
  mjv_freeScene(&scn_);
}

void SceneRenderer::freeContext() {
  if (context_made_) mjr_freeContext(&con_);
  context_made_ = false;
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
  fitToView(lo, hi);
  // The skybox costs a fifth of a frame in llvmpipe (65 -> 53 ms at 1280 x 720, measured); where the
  // floor fills the whole view it cannot be seen, and the frame is the same without it.
  scn_.flags[mjRND_SKYBOX] = floorFillsView(aspect, half_fovy) ? 0 : 1;
}

double SceneRenderer::metresPerPixel(double depth_m) const {
  return 2 * depth_m * std::tan(0.5 * model_copy_->vis.global.fovy * M_PI / 180.0) / height_;
}

void SceneRenderer::fitToView(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  mjModel* m = model_copy_.get();
  const CameraAxes c = cameraAxes();
  const double aspect = static_cast<double>(width_) / height_;
  const double t = std::tan(0.5 * m->vis.global.fovy * M_PI / 180.0);
  // Thin geoms and lines read at this distance: a radius of at least kMinRadiusPx pixels of a 720-row
  // image (as many of a smaller one's rows) at the depth of the camera's point of interest.
  const double min_radius_m = kMinRadiusPx * (height_ / 720.0) * metresPerPixel(cam_.distance);
  min_line_radius_m_ = min_radius_m;
  lines_fitted_ = false;
  for (int g = 0; g < m->ngeom; ++g) {
    const int type = m->geom_type[g];
    if (type != mjGEOM_CAPSULE && type != mjGEOM_CYLINDER && type != mjGEOM_SPHERE) continue;
    mjtNum* size = m->geom_size + 3 * g;
    if (size[0] >= min_radius_m) continue;
    size[0] = min_radius_m;
    // The bounding radius follows (the framing and its test use it).
    m->geom_rbound[g] = type == mjGEOM_SPHERE ? size[0] : type == mjGEOM_CAPSULE ? size[0] + size[1] : std::hypot(size[0], size[1]);
  }
  // Every floor (an axis-aligned plane of the world body below the camera) spans the framed region
  // (frame()'s points, with a quarter of their extent around them). Where the image's four corner rays
  // all meet it within kFloorReach camera distances (a view from above), it spans the whole view, and
  // the sky need not be drawn; where the horizon shows, it is not grown to the horizon (floor and sky
  // would both be drawn there: dearer, measured). Its grid, which MuJoCo draws as that many quads, is
  // 8 x 8: the lights are directional, so a finer grid shades the same and costs a quarter of a
  // multisampled frame in llvmpipe (measured).
  bool resized = false;
  const double margin = 0.25 * std::max(hi.x() - lo.x(), hi.y() - lo.y());
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_PLANE || m->geom_bodyid[g] != 0) continue;
    mjtNum* size = m->geom_size + 3 * g;
    const mjtNum* quat = m->geom_quat + 4 * g;
    if (size[0] <= 0 || size[1] <= 0 || std::abs(quat[0]) < 1 - 1e-12) continue;  // infinite, or tilted
    const mjtNum* p = m->geom_pos + 3 * g;
    if (c.eye.z() <= p[2]) continue;
    double hx = std::max({size[0], std::abs(lo.x() - p[0]) + margin, std::abs(hi.x() - p[0]) + margin});
    double hy = std::max({size[1], std::abs(lo.y() - p[1]) + margin, std::abs(hi.y() - p[1]) + margin});
    const double reach = kFloorReach * cam_.distance;
    bool fills = true;
    double vx = 0, vy = 0;
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        const Eigen::Vector3d ray = c.forward + t * (sx * aspect * c.right + sy * c.up);
        const double along = ray.z() < 0 ? (p[2] - c.eye.z()) / ray.z() : INFINITY;
        if (!(along * ray.norm() <= reach)) {
          fills = false;
          continue;
        }
        const Eigen::Vector3d hit = c.eye + along * ray;
        vx = std::max(vx, 1.02 * std::abs(hit.x() - p[0]));
        vy = std::max(vy, 1.02 * std::abs(hit.y() - p[1]));
      }
    }
    if (fills) hx = std::max(hx, vx), hy = std::max(hy, vy);
    const double grid = std::max(size[2], std::max(hx, hy) / 4);
    resized |= hx != size[0] || hy != size[1] || grid != size[2];
    size[0] = hx, size[1] = hy, size[2] = grid;
  }
  // The context holds the floor's mesh: made again at the next render().
  if (resized) freeContext();
}

void SceneRenderer::fitLines(double thinnest_m) {
  thinnest_line_m_ = thinnest_m;
  lines_fitted_ = true;
}

double SceneRenderer::lineRadius(double width_m) const {
  if (!(width_m > 0)) return width_m;
  if (!(thinnest_line_m_ > 0)) return std::max(width_m, min_line_radius_m_);  // no fitLines(): each on its own
  // At least the thinnest that reads, and in the order of the lines' own widths (a path stays a
  // little thicker than the trace drawn along it: two lines of one radius on one another flicker
  // between each other's colours), without a thick line growing.
  return std::max(width_m, min_line_radius_m_ * std::pow(width_m / thinnest_line_m_, 0.25));
}

void SceneRenderer::makeContext(const std::vector<Polyline>& lines, const std::vector<Marker>& markers) {
  mjModel* m = model_copy_.get();
  const mjData* d = d_.get();
  // Round geoms (and the lines' capsules and markers' spheres) get as many slices as their largest
  // image needs for its outline to lie within kOutlinePx of a circle's (the model's own count at most):
  // most scenes' links are a few pixels across, and each triangle costs in a multisampled frame.
  const CameraAxes c = cameraAxes();
  double largest_px = 0;
  const auto consider = [&](const Eigen::Vector3d& centre, double radius, double bound) {
    const double depth = std::max((centre - c.eye).dot(c.forward) - bound, 1e-3);
    largest_px = std::max(largest_px, radius / metresPerPixel(depth));
  };
  for (int g = 0; g < m->ngeom; ++g) {
    const int type = m->geom_type[g];
    if (type != mjGEOM_CAPSULE && type != mjGEOM_CYLINDER && type != mjGEOM_SPHERE && type != mjGEOM_ELLIPSOID) continue;
    const mjtNum* size = m->geom_size + 3 * g;
    const double radius = type == mjGEOM_ELLIPSOID ? std::max({size[0], size[1], size[2]}) : size[0];
    consider(Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]), radius, m->geom_rbound[g]);
  }
  if (!lines_fitted_ && !lines.empty()) {
    double thinnest = INFINITY;
    for (const auto& l : lines) thinnest = std::min(thinnest, l.width_m);
    fitLines(thinnest);
  }
  for (const auto& l : lines) {
    for (const auto& p : l.points_W) consider(p, lineRadius(l.width_m), 0);
  }
  for (const auto& mk : markers) consider(mk.p_W, mk.radius_m, 0);
  // A polygon of n sides lies within r (1 - cos(pi / n)) of its circle.
  int slices = model_slices_;
  if (largest_px > kOutlinePx) slices = static_cast<int>(std::ceil(M_PI / std::acos(1 - kOutlinePx / largest_px)));
  slices = std::clamp(slices, std::min(kMinSlices, model_slices_), model_slices_);
  m->vis.quality.numslices = slices;
  m->vis.quality.numstacks = std::clamp(static_cast<int>(std::lround(double(slices) * model_stacks_ / model_slices_)),
                                        std::min(kMinStacks, model_stacks_), model_stacks_);
  // HUD text sized to the image: 150 % at 720 p, smaller below, so that it never hides the robot.
  const int font = height_ >= 640 ? mjFONTSCALE_150 : height_ >= 400 ? mjFONTSCALE_100 : mjFONTSCALE_50;
  mjr_makeContext(m, &con_, font);
  context_made_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    freeContext();
    throw std::runtime_error("MuJoCo: offscreen framebuffer unavailable in this OpenGL context");
  }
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
    mjv_makeConnector(g, mjGEOM_CAPSULE, lineRadius(line.width_m), a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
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
  if (!context_made_) makeContext(lines, markers);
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
