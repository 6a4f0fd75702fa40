#include "render/render_module.h"

extern "C" __attribute__((visibility("default"))) const robosim::render::RenderModule* robosim_render_module() {
  static const robosim::render::RenderModule module{robosim::render::kRenderModuleAbi, &robosim::render::renderRun};
  return &module;
}
