#include "render/frame_layers.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

namespace robosim::render {

namespace {
void checkComplete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char hex[16];
    std::snprintf(hex, sizeof(hex), "0x%04x", status);
    throw std::runtime_error(std::string("OpenGL: the frame's ") + what + " framebuffer is incomplete (status " + hex + ")");
  }
}

// An RGBA8 renderbuffer of width x height as the colour of a new framebuffer (left bound).
void makeColourFramebuffer(int width, int height, unsigned& fbo, unsigned& rb, const char* what) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  checkComplete(what);
}
}  // namespace

FrameLayers::FrameLayers(int width, int height)
    : width_(width), height_(height), rgba_(static_cast<size_t>(width) * height * 4) {
  GLint previous_fbo = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous_fbo);
  try {
    makeColourFramebuffer(width, height, background_fbo_, background_rb_, "background");
    makeColourFramebuffer(width, height, output_fbo_, output_rb_, "output");
    // The foreground is a texture: it is drawn over the background, by premultiplied alpha.
    glGenFramebuffers(1, &foreground_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, foreground_fbo_);
    glGenTextures(1, &foreground_tex_);
    glBindTexture(GL_TEXTURE_2D, foreground_tex_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    // One texel a pixel: nearest, no mipmaps.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, foreground_tex_, 0);
    checkComplete("foreground");
  } catch (...) {
    glBindFramebuffer(GL_FRAMEBUFFER, previous_fbo);
    release();
    throw;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, previous_fbo);
}

FrameLayers::~FrameLayers() { release(); }

void FrameLayers::release() {
  const unsigned fbos[] = {background_fbo_, foreground_fbo_, output_fbo_};
  const unsigned rbs[] = {background_rb_, output_rb_};
  for (unsigned f : fbos) {
    if (f) glDeleteFramebuffers(1, &f);
  }
  for (unsigned r : rbs) {
    if (r) glDeleteRenderbuffers(1, &r);
  }
  if (foreground_tex_) glDeleteTextures(1, &foreground_tex_);
  background_fbo_ = foreground_fbo_ = output_fbo_ = background_rb_ = output_rb_ = foreground_tex_ = 0;
}

void FrameLayers::blit(unsigned from_fbo, unsigned to_fbo, const PixelRect& r) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from_fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to_fbo);
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
  // A multisampled source is resolved: the same rectangle in both (OpenGL 3's rule for a resolve).
  glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void FrameLayers::storeBackground(unsigned drawn_fbo) { blit(drawn_fbo, background_fbo_, {0, 0, width_, height_}); }

void FrameLayers::storeForeground(unsigned drawn_fbo, const PixelRect& r) {
  if (!r.empty()) blit(drawn_fbo, foreground_fbo_, r);
}

void FrameLayers::composite(const PixelRect& r) {
  blit(background_fbo_, output_fbo_, {0, 0, width_, height_});
  if (r.empty()) return;
  glBindFramebuffer(GL_FRAMEBUFFER, output_fbo_);
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
  // MuJoCo's fixed-function state is left as it was: every attribute and both matrices saved.
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  // Texture unit 0 for the texture matrix and the quad's texture (MuJoCo may leave unit 1 active);
  // unit 1 (MuJoCo's shadow map) off.
  glActiveTexture(GL_TEXTURE1);
  for (GLenum cap : {GL_TEXTURE_2D, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q}) glDisable(cap);
  glActiveTexture(GL_TEXTURE0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, width_, 0, height_, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glMatrixMode(GL_TEXTURE);
  glPushMatrix();
  glLoadIdentity();
  glViewport(0, 0, width_, height_);
  for (GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_LIGHTING, GL_FOG, GL_CULL_FACE, GL_ALPHA_TEST,
                     GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q, GL_TEXTURE_CUBE_MAP,
                     GL_CLIP_PLANE0, GL_COLOR_MATERIAL, GL_MULTISAMPLE}) {
    glDisable(cap);
  }
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, foreground_tex_);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  // The foreground is premultiplied (drawn over a transparent clear, its edges' samples averaged):
  // out = fg + (1 - fg_alpha) bg.
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const float u0 = float(r.x0) / width_, u1 = float(r.x1) / width_;
  const float v0 = float(r.y0) / height_, v1 = float(r.y1) / height_;
  glBegin(GL_QUADS);
  glTexCoord2f(u0, v0);
  glVertex2i(r.x0, r.y0);
  glTexCoord2f(u1, v0);
  glVertex2i(r.x1, r.y0);
  glTexCoord2f(u1, v1);
  glVertex2i(r.x1, r.y1);
  glTexCoord2f(u0, v1);
  glVertex2i(r.x0, r.y1);
  glEnd();
  glBindTexture(GL_TEXTURE_2D, 0);
  glMatrixMode(GL_TEXTURE);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopAttrib();
}

void FrameLayers::bindOutput() {
  glBindFramebuffer(GL_FRAMEBUFFER, output_fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
}

void FrameLayers::read(std::vector<unsigned char>& rgb) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, output_fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  // RGBA is llvmpipe's own layout: read as it is (RGB costs a conversion, 1.5 ms a 1280 x 720 frame),
  // then dropped to RGB and turned top row first in one pass.
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  glPopClientAttrib();
  rgb.resize(static_cast<size_t>(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const unsigned char* src = rgba_.data() + static_cast<size_t>(height_ - 1 - y) * width_ * 4;
    unsigned char* dst = rgb.data() + static_cast<size_t>(y) * width_ * 3;
    for (int x = 0; x < width_; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
}

}  // namespace robosim::render
