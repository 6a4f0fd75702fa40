#include "render/osmesa_context.h"

#include <stdexcept>
#include <string>

#include <GL/osmesa.h>

namespace robosim::render {

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), buffer_(static_cast<size_t>(width) * height * 4) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: cannot create an offscreen OpenGL context");
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: cannot make the context current at " + std::to_string(width) + "x" +
                             std::to_string(height));
  }
  ctx_ = ctx;
}

void OsmesaContext::makeCurrent() {
  if (!ctx_ || OSMesaGetCurrentContext() == static_cast<OSMesaContext>(ctx_)) return;
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesa: cannot make the context current again");
  }
}

OsmesaContext::~OsmesaContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

}  // namespace robosim::render
