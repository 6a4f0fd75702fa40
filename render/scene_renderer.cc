#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "render/line_simplify.h"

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
  // The GL context (meshes, the floor, textures, fonts) is made at the first render(), once the
  // camera is known: the floor is sized to the view and round geoms tessellated for their size in it.
}

SceneRenderer::~SceneRenderer() {
  freeContext();
  mjv_freeScene(&scn_);
}

void SceneRenderer::freeContext() {
  if (layers_ || context_made_) gl_.makeCurrent();  // its GL objects are named in its own context
  layers_.reset();
  if (context_made_) mjr_freeContext(&con_);
  context_made_ = false;
  background_drawn_ = false;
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
  background_drawn_ = false;  // seen from elsewhere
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
  // A sphere's stacks span half a turn where its slices span a whole one: half as many keep its outline
  // (seen from the side) as close to a circle. A tube's stacks run along it and change nothing there.
  m->vis.quality.numstacks = std::clamp((slices + 1) / 2, std::min(kMinStacks, model_stacks_), model_stacks_);
  // HUD text sized to the image: 150 % at 720 p, smaller below, so that it never hides the robot.
  const int font = height_ >= 640 ? mjFONTSCALE_150 : height_ >= 400 ? mjFONTSCALE_100 : mjFONTSCALE_50;
  mjr_makeContext(m, &con_, font);
  context_made_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    freeContext();
    throw std::runtime_error("MuJoCo: offscreen framebuffer unavailable in this OpenGL context");
  }
  try {
    layers_ = std::make_unique<FrameLayers>(width_, height_);
  } catch (...) {
    freeContext();
    throw;
  }
  mjr_restoreBuffer(&con_);
  layerable_ = backgroundIsStatic();
}

bool SceneRenderer::backgroundIsStatic() const {
  const mjModel* m = model_copy_.get();
  // A shadow or a reflection of the robot on the floor, or a light that moves, changes the background.
  if (m->vis.quality.shadowsize > 0 && scn_.flags[mjRND_SHADOW]) {
    for (int i = 0; i < m->nlight; ++i) {
      if (m->light_castshadow[i]) return false;
    }
  }
  for (int i = 0; i < m->nlight; ++i) {
    if (m->light_bodyid[i] != 0 || m->light_mode[i] != mjCAMLIGHT_FIXED) return false;
  }
  if (scn_.flags[mjRND_REFLECTION]) {
    for (int i = 0; i < m->nmat; ++i) {
      if (m->mat_reflectance[i] > 0) return false;
    }
  }
  return true;
}

bool SceneRenderer::isFloor(const mjvGeom& g, double eye_z) const {
  const mjModel* m = model_copy_.get();
  if (g.type != mjGEOM_PLANE || g.objtype != mjOBJ_GEOM || g.objid < 0 || g.objid >= m->ngeom) return false;
  const int id = g.objid;
  return m->geom_bodyid[id] == 0 && std::abs(m->geom_quat[4 * id]) >= 1 - 1e-12 && eye_z > g.pos[2];
}

int SceneRenderer::partitionFloors() {
  const double eye_z = cameraAxes().eye.z();
  mjvGeom* begin = scn_.geoms;
  mjvGeom* mid = std::stable_partition(begin, begin + scn_.ngeom, [&](const mjvGeom& g) { return !isFloor(g, eye_z); });
  return static_cast<int>(mid - begin);
}

bool SceneRenderer::foregroundRect(PixelRect& r) {
  const mjModel* m = model_copy_.get();
  // Side-by-side stereo and the scene's own transform are not in the rectangle's arithmetic.
  if (scn_.stereo != mjSTEREO_NONE || scn_.enabletransform) return false;
  const double eye_z = cameraAxes().eye.z();
  floor_z_.clear();
  for (int i = 0; i < scn_.ngeom; ++i) {
    if (isFloor(scn_.geoms[i], eye_z)) floor_z_.push_back(scn_.geoms[i].pos[2]);
  }
  // mjr_render's camera: the average of the two eyes' (each is half the eyes' distance to a side).
  const mjvGLCamera cam = mjv_averageCamera(scn_.camera, scn_.camera + 1);
  const Eigen::Vector3d pos(cam.pos[0], cam.pos[1], cam.pos[2]);
  const Eigen::Vector3d fwd(cam.forward[0], cam.forward[1], cam.forward[2]);
  const Eigen::Vector3d up(cam.up[0], cam.up[1], cam.up[2]);
  const Eigen::Vector3d right = fwd.cross(up);
  const double n = cam.frustum_near, b = cam.frustum_bottom, t = cam.frustum_top;
  const double half_w = 0.5 * (t - b) * width_ / height_, left = cam.frustum_center - half_w;
  const PixelRect whole{0, 0, width_, height_};
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;  // on the near plane
  bool covers_all = false;
  for (int i = 0; i < scn_.ngeom; ++i) {
    const mjvGeom& g = scn_.geoms[i];
    if (isFloor(g, eye_z)) continue;
    if (g.rgba[3] <= 0) continue;                   // not drawn
    if (g.rgba[3] < 0.995f) return false;           // mjr_render's transparent: its alpha is not coverage
    if (g.label[0]) return false;                   // a label is drawn in pixels, clipped by the rectangle
    if (!std::isfinite(g.pos[0]) || !std::isfinite(g.pos[1]) || !std::isfinite(g.pos[2])) return false;
    const double s0 = g.size[0], s1 = g.size[1], s2 = g.size[2];
    const double az0 = g.mat[6], az1 = g.mat[7], az2 = g.mat[8];  // the world z of the geom's axes
    double radius = 0, drop = 0;  // bounding sphere about pos; how far below pos the geom reaches [m]
    switch (g.type) {
      case mjGEOM_SPHERE: radius = drop = s0; break;
      case mjGEOM_CAPSULE: radius = s0 + s2, drop = s2 * std::abs(az2) + s0; break;
      case mjGEOM_CYLINDER:
        radius = std::hypot(s0, s2), drop = s2 * std::abs(az2) + s0 * std::sqrt(std::max(0.0, 1 - az2 * az2));
        break;
      case mjGEOM_BOX:
        radius = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2), drop = s0 * std::abs(az0) + s1 * std::abs(az1) + s2 * std::abs(az2);
        break;
      case mjGEOM_ELLIPSOID:
        radius = std::max({s0, s1, s2}), drop = std::sqrt(std::pow(s0 * az0, 2) + std::pow(s1 * az1, 2) + std::pow(s2 * az2, 2));
        break;
      case mjGEOM_MESH:
        if (g.objtype != mjOBJ_GEOM || g.objid < 0 || g.objid >= m->ngeom) return false;
        radius = drop = m->geom_rbound[g.objid];
        break;
      case mjGEOM_PLANE: case mjGEOM_HFIELD: case mjGEOM_SKIN: case mjGEOM_NONE:
        return false;                                // unbounded, or of no known extent
      default:                                       // arrows, lines, labels: from pos along their axis
        radius = drop = 2 * (s0 + s1 + s2);
    }
    if (!std::isfinite(radius)) return false;
    for (double z : floor_z_) {
      if (g.pos[2] - drop < z - 1e-4) return false;  // the floor would hide some of it
    }
    const Eigen::Vector3d v = Eigen::Vector3d(g.pos[0], g.pos[1], g.pos[2]) - pos;
    const double depth = v.dot(fwd);
    if (depth + radius > 0.7 * cam.frustum_far) return false;  // the skybox (at 0.7 far) would hide some of it
    if (depth - radius <= n) {
      covers_all = true;                             // reaches the near plane: its image has no bound
      continue;
    }
    // Over the sphere, x / depth lies between its extremes at the ends of both ranges.
    const double vx = v.dot(right), vy = v.dot(up), d0 = depth - radius, d1 = depth + radius;
    x_lo = std::min({x_lo, n * (vx - radius) / d0, n * (vx - radius) / d1});
    x_hi = std::max({x_hi, n * (vx + radius) / d0, n * (vx + radius) / d1});
    y_lo = std::min({y_lo, n * (vy - radius) / d0, n * (vy - radius) / d1});
    y_hi = std::max({y_hi, n * (vy + radius) / d0, n * (vy + radius) / d1});
  }
  if (covers_all) {
    r = whole;
    return true;
  }
  if (!(x_lo <= x_hi)) {
    r = PixelRect{};
    return true;
  }
  // To pixels, a pixel's margin around (multisampled edges), inside the image (clamped before the cast).
  const double px = width_ / (2 * half_w), py = height_ / (t - b);
  const auto pixel = [](double v, int hi) { return static_cast<int>(std::clamp(v, 0.0, double(hi))); };
  r.x0 = pixel(std::floor((x_lo - left) * px) - 1, width_);
  r.x1 = pixel(std::ceil((x_hi - left) * px) + 1, width_);
  r.y0 = pixel(std::floor((y_lo - b) * py) - 1, height_);
  r.y1 = pixel(std::ceil((y_hi - b) * py) + 1, height_);
  return true;
}

void SceneRenderer::renderForeground(int n, const PixelRect& r) {
  const mjvGLCamera saved[2] = {scn_.camera[0], scn_.camera[1]};
  const int ngeom = scn_.ngeom;
  const mjtByte skybox = scn_.flags[mjRND_SKYBOX];
  // The frustum of r alone (MuJoCo sets its left and right from the viewport's aspect about the centre).
  for (mjvGLCamera& c : scn_.camera) {
    const double pixel = (c.frustum_top - c.frustum_bottom) / height_;
    const double left = c.frustum_center - 0.5 * pixel * width_;
    c.frustum_center = static_cast<float>(left + 0.5 * (r.x0 + r.x1) * pixel);
    const double bottom = c.frustum_bottom;
    c.frustum_bottom = static_cast<float>(bottom + r.y0 * pixel);
    c.frustum_top = static_cast<float>(bottom + r.y1 * pixel);
  }
  scn_.ngeom = n;
  scn_.flags[mjRND_SKYBOX] = 0;
  mjr_restoreBuffer(&con_);
  mjr_render(mjrRect{r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0}, &scn_, &con_);
  scn_.flags[mjRND_SKYBOX] = skybox;
  scn_.ngeom = ngeom;
  scn_.camera[0] = saved[0];
  scn_.camera[1] = saved[1];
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
  // Drawn through as few of its points as keep it within kOutlinePx of all of them (at the depth of its
  // nearest point), as round geoms are tessellated: each capsule costs hundreds of triangles.
  const CameraAxes c = cameraAxes();
  double nearest = INFINITY;
  for (const auto& p : line.points_W) nearest = std::min(nearest, (p - c.eye).dot(c.forward));
  const double tol_m = kOutlinePx * metresPerPixel(std::max(nearest, 1e-3));
  const std::vector<size_t> through = simplifiedLine(line.points_W, tol_m, kMaxLineSegments);
  for (size_t k = 1; k < through.size(); ++k) {
    if (scn_.ngeom >= scn_.maxgeom) return;
    mjvGeom* g = scn_.geoms + scn_.ngeom;
    mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, line.rgba.data());
    const auto& a = line.points_W[through[k - 1]];
    const auto& b = line.points_W[through[k]];
    mjv_makeConnector(g, mjGEOM_CAPSULE, lineRadius(line.width_m), a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    g->category = mjCAT_DECOR;
    g->emission = 0.4f;
    scn_.ngeom++;
  }
}

void SceneRenderer::render(const double* qpos, const std::vector<Polyline>& lines, const std::vector<Marker>& markers,
                           const std::string& hud_labels, const std::string& hud_values, const std::string& caption,
                           std::vector<unsigned char>& rgb) {
  mjModel* m = model_copy_.get();
  mjData* d = d_.get();
  if (m->nq > 0) std::memcpy(d->qpos, qpos, sizeof(mjtNum) * m->nq);  // a welded robot (nq = 0) has no qpos at all
  mj_forward(m, d);
  gl_.makeCurrent();  // another renderer's may be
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
  const auto draw_hud = [&] {
    if (!hud_labels.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, hud_labels.c_str(), hud_values.c_str(), &con_);
    if (!caption.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, caption.c_str(), nullptr, &con_);
  };
  PixelRect rect;
  if (!layered_allowed_ || !layerable_ || !foregroundRect(rect)) {
    // One pass, MuJoCo's own: the scene as it is, the HUD, the read-back (bottom row first).
    mjr_restoreBuffer(&con_);
    mjr_render(viewport, &scn_, &con_);
    draw_hud();
    bottom_up_.resize(static_cast<size_t>(width_) * height_ * 3);
    mjr_readPixels(bottom_up_.data(), nullptr, viewport, &con_);
    rgb.resize(bottom_up_.size());
    const size_t row = static_cast<size_t>(width_) * 3;
    for (int y = 0; y < height_; ++y) std::memcpy(rgb.data() + y * row, bottom_up_.data() + (height_ - 1 - y) * row, row);
    ++counts_.whole;
    return;
  }
  // As layers: the floors after the rest (the background is drawn from them alone).
  const int n_foreground = partitionFloors();
  if (!background_drawn_) {
    // The floors and the sky alone, whole: kept while the camera stands still.
    mjvGeom* const geoms = scn_.geoms;
    const int ngeom = scn_.ngeom;
    scn_.geoms += n_foreground;
    scn_.ngeom -= n_foreground;
    mjr_restoreBuffer(&con_);
    mjr_render(viewport, &scn_, &con_);
    scn_.geoms = geoms;
    scn_.ngeom = ngeom;
    layers_->storeBackground(con_.offFBO);
    background_drawn_ = true;
  }
  if (!rect.empty()) {
    renderForeground(n_foreground, rect);
    layers_->storeForeground(con_.offFBO, rect);
  }
  layers_->composite(rect);
  // The HUD on the output (not multisampled: its box and glyphs lie on whole pixels).
  layers_->bindOutput();
  draw_hud();
  layers_->read(rgb);
  mjr_restoreBuffer(&con_);
  ++counts_.layered;
  counts_.foreground_px += rect.area();
}

}  // namespace robosim::render
