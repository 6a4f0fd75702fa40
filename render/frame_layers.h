// A video frame as layers (SceneRenderer's): the static background (the floors and the sky, which do
// not change while the camera stands still) drawn and resolved once; the moving foreground (the robot,
// the lines, the markers) drawn each frame, multisampled, in just the rectangle of the image it covers,
// over a transparent clear; the two composited by premultiplied alpha ("over"); the HUD drawn on top.
// Multisampling is most of a frame's cost in llvmpipe, and the robot covers a fraction of the image: the
// samples are spent where the edges are. It relies on MuJoCo 2.2's mjr_render clearing to (0, 0, 0, 0)
// and drawing an opaque geom with alpha 1: a resolved pixel's alpha is then its coverage. Needs the
// OpenGL context current and MuJoCo's offscreen buffer made; each call leaves its own framebuffers
// bound (mjr_restoreBuffer before MuJoCo draws again). Used by SceneRenderer::render, which decides
// what goes in which layer and when a frame must be drawn in one pass instead.
#pragma once

#include <vector>

namespace robosim::render {

// A rectangle of the image in OpenGL's pixels: x to the right, y up from the bottom row; x1, y1 exclusive.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long area() const { return empty() ? 0 : static_cast<long>(x1 - x0) * (y1 - y0); }
};

class FrameLayers {
 public:
  // width x height pixels: the background, the foreground (a texture) and the output framebuffers.
  // Throws std::runtime_error where OpenGL cannot make them.
  FrameLayers(int width, int height);
  ~FrameLayers();
  FrameLayers(const FrameLayers&) = delete;
  FrameLayers& operator=(const FrameLayers&) = delete;

  // Resolves (or copies, where it is not multisampled) the whole of `drawn_fbo` into the background.
  void storeBackground(unsigned drawn_fbo);
  // Resolves `r` of `drawn_fbo` (the foreground, drawn over a (0, 0, 0, 0) clear) into the foreground.
  void storeForeground(unsigned drawn_fbo, const PixelRect& r);
  // The output: the background (storeBackground() first) with the foreground's `r` composited over it.
  void composite(const PixelRect& r);
  // Binds the output for drawing (the HUD goes on top of it) and reading.
  void bindOutput();
  // The output as RGB, width x height x 3, top row first.
  void read(std::vector<unsigned char>& rgb);

 private:
  void release();
  void blit(unsigned from_fbo, unsigned to_fbo, const PixelRect& r);

  int width_, height_;
  unsigned background_fbo_ = 0, background_rb_ = 0;
  unsigned foreground_fbo_ = 0, foreground_tex_ = 0;
  unsigned output_fbo_ = 0, output_rb_ = 0;
  std::vector<unsigned char> rgba_;  // glReadPixels' (bottom row first)
};

}  // namespace robosim::render
