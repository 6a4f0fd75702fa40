// render::renderRun() of the renderer module (render/render_module.h), loaded on the first call: the
// binaries do not link OSMesa, LLVM or FFmpeg, so a run that draws nothing does not load them.
#pragma once

#include <string>
#include <vector>

#include "render/run_renderer.h"

namespace robosim::app {

// render::renderRun, in the module. Throws std::runtime_error naming the module's file and the loader's reason
// when the module cannot be loaded (an output error: what was written before stays).
void renderRunInModule(const scenarios::Run& run, const scenarios::Visuals& visuals, const std::string& caption,
                       const render::RunRenderOptions& options, const std::string& dir, std::vector<std::string>& written);

}  // namespace robosim::app
