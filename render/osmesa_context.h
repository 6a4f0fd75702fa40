// Offscreen OpenGL context (Mesa OSMesa, software). MuJoCo's glad finds OSMesa's
// symbols in the process; libEGL must not be loaded (glad would pick EGL first).
#pragma once

#include <vector>

namespace robosim::render {

class OsmesaContext {
 public:
  // Creates and makes current an RGBA context with a depth buffer of width x height.
  // Throws std::runtime_error if Mesa cannot create it.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;
  // Makes it the thread's current context again (after another's was made current).
  void makeCurrent();

 private:
  void* ctx_ = nullptr;  // OSMesaContext
  int width_, height_;
  std::vector<unsigned char> buffer_;
};

}  // namespace robosim::render
