// The renderer as a module loaded at run time (librobosim_render_module.so): OSMesa pulls in
// LLVM and FFmpeg a hundred libraries more, whose loading costs every process ~0.1 s of CPU
// before main(). Linked into the binaries, that was paid by every run, `--render none`, `--help`
// and each test too; as a module it is paid by the runs that draw (app/render_loader.cc).
#pragma once

#include "render/run_renderer.h"

namespace robosim::render {

// Raised when the module's interface changes (the loader refuses a module of another version).
constexpr int kRenderModuleAbi = 3;  // 2: RunRenderOptions::draft; 3: RenderTiming's layered frames

struct RenderModule {
  int abi;  // kRenderModuleAbi of the module's build
  decltype(&renderRun) render_run;
};

}  // namespace robosim::render

// The module's one exported symbol.
extern "C" const robosim::render::RenderModule* robosim_render_module();
