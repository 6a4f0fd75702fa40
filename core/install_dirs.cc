#include "core/install_dirs.h"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

namespace robosim::core {
namespace fs = std::filesystem;

namespace {

// The prefix this library was installed into: its folder is <prefix>/<ROBOSIM_INSTALL_LIBDIR> and
// <prefix>/<ROBOSIM_INSTALL_DATADIR>/robosim/models exists. Empty otherwise (a build tree).
const fs::path& installPrefix() {
  static const fs::path prefix = [] {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&installedDataDir), &info) == 0 || !info.dli_fname) return fs::path();
    std::error_code ec;
    fs::path lib = fs::weakly_canonical(fs::absolute(info.dli_fname, ec).parent_path(), ec);
    if (ec) return fs::path();
    // As many levels up as the library folder has components ("lib", "lib/x86_64-linux-gnu").
    fs::path candidate = lib;
    for (const auto& part : fs::path(ROBOSIM_INSTALL_LIBDIR)) {
      (void)part;
      candidate = candidate.parent_path();
    }
    if (lib != candidate / ROBOSIM_INSTALL_LIBDIR) return fs::path();
    if (!fs::is_directory(candidate / ROBOSIM_INSTALL_DATADIR / "robosim" / "models", ec)) return fs::path();
    return candidate;
  }();
  return prefix;
}

}  // namespace

std::string installedDataDir() {
  const fs::path& p = installPrefix();
  return p.empty() ? std::string() : (p / ROBOSIM_INSTALL_DATADIR / "robosim").string();
}

std::string installedModuleDir() {
  const fs::path& p = installPrefix();
  return p.empty() ? std::string() : (p / ROBOSIM_INSTALL_LIBDIR / "robosim").string();
}

}  // namespace robosim::core
