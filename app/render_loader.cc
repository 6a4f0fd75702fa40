#include "app/render_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "core/install_dirs.h"
#include "render/render_module.h"

namespace robosim::app {
namespace {

const render::RenderModule& module() {
  static const render::RenderModule* loaded = nullptr;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    // The file ROBOSIM_RENDER_MODULE names, or the installed one (lib/robosim/), or the build tree's.
    const char* env = std::getenv("ROBOSIM_RENDER_MODULE");
    const std::string installed = core::installedModuleDir();
    const std::string path = env && *env         ? std::string(env)
                             : installed.empty() ? std::string(ROBOSIM_RENDER_MODULE)
                                                 : installed + "/librobosim_render_module.so";
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      failure = std::string("cannot load the renderer module ") + path + ": " + (why ? why : "unknown reason");
      return;
    }
    using Entry = const render::RenderModule* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "robosim_render_module"));
    if (!entry) {
      failure = std::string("the renderer module ") + path + " has no symbol robosim_render_module";
      return;
    }
    const render::RenderModule* m = entry();
    if (!m || m->abi != render::kRenderModuleAbi) {
      failure = std::string("the renderer module ") + path + " is of another build (interface version " +
                (m ? std::to_string(m->abi) : std::string("none")) + ", this binary's " +
                std::to_string(render::kRenderModuleAbi) + "): rebuild";
      return;
    }
    loaded = m;  // never unloaded: its code runs until the process ends
  });
  if (!loaded) throw std::runtime_error(failure);
  return *loaded;
}

}  // namespace

void renderRunInModule(const scenarios::Run& run, const scenarios::Visuals& visuals, const std::string& caption,
                       const render::RunRenderOptions& options, const std::string& dir, std::vector<std::string>& written) {
  module().render_run(run, visuals, caption, options, dir, written);
}

}  // namespace robosim::app
