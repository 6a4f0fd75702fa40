// Renders a MuJoCo model offscreen with overlays: polylines drawn in the scene (desired
// path, end-effector trace) and a text HUD. One OSMesa context per renderer.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "render/frame_layers.h"
#include "render/osmesa_context.h"
#include "core/mujoco_handles.h"

namespace robosim::render {

enum class View { kTopDown, kOblique, kFront, kObliqueLeft };

// A sphere drawn at a point (e.g. the moving reference p_d(t)).
struct Marker {
  Eigen::Vector3d p_W;
  std::array<float, 4> rgba{0.1f, 0.65f, 0.2f, 1.0f};
  double radius_m = 0.06;
};

struct Polyline {
  std::vector<Eigen::Vector3d> points_W;  // world [m]
  std::array<float, 4> rgba{0.1f, 0.6f, 0.2f, 1.0f};
  double width_m = 0.02;                  // drawn as capsules of this radius
};

class SceneRenderer {
 public:
  // m: model to draw (not owned). width, height in pixels. multisamples: the offscreen buffer's
  // samples per pixel (-1: the model's <quality offsamples>; 0: none, --quality draft). Throws
  // std::runtime_error.
  SceneRenderer(const mjModel* m, int width, int height, int multisamples = -1);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Sets a free camera that keeps every point in view, and fits the drawing to it: each floor grows to
  // span the points (and the whole view where it can: from above), links and lines thinner than a few pixels are drawn that thick (their
  // bounding spheres, geomSpheres(), grow with them). From above (kTopDown) for planar robots
  // moving on a horizontal plane, from the front (kFront: x right, z up) for systems in the x-z
  // plane, from the front-left (kObliqueLeft) for a left arm reaching forward (+x) beside a body at -y,
  // plane, else from an oblique angle. azimuth_deg (finite) turns an oblique view's camera to that
  // heading (MuJoCo's azimuth: the horizontal direction the camera looks along).
  void frame(const std::vector<Eigen::Vector3d>& points_W, View view, double azimuth_deg = NAN);
  // Lines (paths, the trace, segments) are drawn at least a few pixels thick in the view the last
  // frame() set, the thinner ones no thicker than the thicker: thinnest_m is the thinnest radius
  // the renderer will be given (call after frame(); without it, the first render()'s lines').
  // lineRadius: a line's radius as drawn [m].
  void fitLines(double thinnest_m);
  double lineRadius(double width_m) const;
  // Every visible geom of the model at qpos but the planes (a floor is unbounded): its centre and
  // bounding radius [m], appended to `out`.
  void geomSpheres(const double* qpos, std::vector<std::pair<Eigen::Vector3d, double>>& out);
  // Whether a sphere lies wholly inside the image of the camera the last frame() set.
  bool inView(const Eigen::Vector3d& centre, double radius) const;
  // Whether the last frame() left the skybox to draw (it is skipped where the floor fills the view).
  bool drawsSkybox() const { return scn_.flags[mjRND_SKYBOX] != 0; }
  // The skybox on or off whatever the view (a test's comparison).
  void setSkybox(bool on) {
    scn_.flags[mjRND_SKYBOX] = on ? 1 : 0;
    background_drawn_ = false;
  }
  // Frames drawn as layers (frame_layers.h: the floors and sky once, the rest over them in the part of
  // the image it covers) or else in one pass; off: always in one pass (a test's comparison).
  void setLayered(bool on) { layered_allowed_ = on; }
  struct FrameCounts {
    long layered = 0, whole = 0;  // frames drawn as layers, in one pass
    long foreground_px = 0;       // the foreground rectangles' pixels, over the layered frames
  };
  const FrameCounts& frameCounts() const { return counts_; }
  void frame(const std::vector<Eigen::Vector3d>& points_W, bool top_down) {
    frame(points_W, top_down ? View::kTopDown : View::kOblique);
  }

  // Draws the model at qpos (nq) with the lines, markers and a HUD (two text columns: labels and
  // values, one line each). rgb: width x height x 3, top row first.
  void render(const double* qpos, const std::vector<Polyline>& lines, const std::vector<Marker>& markers,
              const std::string& hud_labels, const std::string& hud_values, const std::string& caption,
              std::vector<unsigned char>& rgb);
  void render(const double* qpos, const std::vector<Polyline>& lines, const std::string& hud_labels,
              const std::string& hud_values, const std::string& caption, std::vector<unsigned char>& rgb) {
    render(qpos, lines, {}, hud_labels, hud_values, caption, rgb);
  }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void addLine(const Polyline& line);
  // frame()'s second half: the floors and thin geoms of model_copy_ fitted to the camera and to the
  // framed points' box lo..hi (world) [m].
  void fitToView(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  // The GL context for model_copy_ as fitted, round geoms tessellated for their size in the view.
  void makeContext(const std::vector<Polyline>& lines, const std::vector<Marker>& markers);
  void freeContext();
  // Whether this model can be drawn as layers at all: nothing the robot does changes the background
  // (no shadows, no reflections, every light fixed in the world). makeContext sets layerable_ from it.
  bool backgroundIsStatic() const;
  // A floor, the background's: a plane of the world, facing up (axis-aligned), below the camera (at
  // height eye_z [m]). It is the same in every frame while the camera stands still, and nothing above
  // it can be hidden by it.
  bool isFloor(const mjvGeom& g, double eye_z) const;
  // Moves scn_'s floors after the rest; returns how many come before them.
  int partitionFloors();
  // The pixels that scn_'s geoms but the floors cover (bounding spheres, a pixel's margin), floor_z_
  // the floors' heights [m]; false where the frame cannot be composited: a see-through geom (its alpha
  // is not coverage), a plane, a label, a geom reaching below a floor (the floor would hide part of
  // it) or beyond the skybox, one not finite, stereo or a scene transform.
  bool foregroundRect(PixelRect& r);
  // Draws the first n geoms of scn_ in r alone: the cameras' frusta narrowed to r, the skybox off.
  void renderForeground(int n, const PixelRect& r);
  // The width of a pixel at depth_m in front of the camera [m].
  double metresPerPixel(double depth_m) const;
  // Every corner ray of the camera meets an opaque, axis-aligned plane of the world below it.
  bool floorFillsView(double aspect, double half_fovy) const;
  // The free camera's eye and axes (MuJoCo's: looking along `forward`, `up` in the image).
  struct CameraAxes {
    Eigen::Vector3d eye, forward, up, right;
  };
  CameraAxes cameraAxes() const;

  int width_, height_;
  OsmesaContext gl_;
  core::ModelPtr model_copy_;  // with the offscreen buffer size set for this renderer
  core::DataPtr d_;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjrContext con_;
  bool context_made_ = false;
  std::unique_ptr<FrameLayers> layers_;
  bool layered_allowed_ = true;
  bool layerable_ = false;          // backgroundIsStatic(), when the context was made
  bool background_drawn_ = false;   // layers_ holds the background of the current view
  std::vector<double> floor_z_;     // the floors' heights in the last foregroundRect() [m]
  std::vector<unsigned char> bottom_up_;  // a one-pass frame as mjr_readPixels reads it
  FrameCounts counts_;
  int model_slices_ = 28, model_stacks_ = 16;  // the model's <quality numslices numstacks>
  double min_line_radius_m_ = 0;                // frame()'s thinnest line
  double thinnest_line_m_ = 0;                  // fitLines()'s
  bool lines_fitted_ = false;
};

}  // namespace robosim::render
