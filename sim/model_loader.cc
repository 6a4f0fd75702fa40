#include "sim/model_loader.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>

namespace robosim::sim {
namespace fs = std::filesystem;

namespace {
void throwingError(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }
void printingWarning(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

// MuJoCo runs its collision pipeline (broad phase, the constraint set-up) at every evaluation even
// when no two geoms can ever touch — a third of a small model's step. Where no pair can collide
// (no geom's contype meets another's conaffinity, no explicit <pair>), switching contacts off
// changes no result, bit for bit, and saves that time.
ModelPtr withoutImpossibleContacts(ModelPtr m) {
  int contype = 0, conaffinity = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    contype |= m->geom_contype[g];
    conaffinity |= m->geom_conaffinity[g];
  }
  if ((contype & conaffinity) == 0 && m->npair == 0) m->opt.disableflags |= mjDSBL_CONTACT;
  return m;
}
}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throwingError;
    mju_user_warning = printingWarning;
  });
}

std::string resolveModelPath(const std::string& path) {
  if (path.empty()) throw ModelError("model path is empty");
  if (fs::is_regular_file(path)) return path;
  const fs::path in_source = fs::path(ROBOSIM_SOURCE_DIR) / path;
  if (fs::path(path).is_relative() && fs::is_regular_file(in_source)) return in_source.string();
  if (fs::exists(path)) throw ModelError("model path is not a regular file: " + path);
  throw ModelError("model file not found: '" + path + "' (looked in the working directory and in " +
                   std::string(ROBOSIM_SOURCE_DIR) + ")");
}

ModelPtr loadModel(const std::string& path) {
  installMujocoHandlers();
  const std::string resolved = resolveModelPath(path);
  char error[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(resolved.c_str(), nullptr, error, sizeof(error));
  } catch (const std::exception& e) {
    throw ModelError("cannot load model '" + path + "': " + e.what());
  }
  if (!m) throw ModelError("cannot load model '" + path + "': " + error);
  return withoutImpossibleContacts(ModelPtr(m));
}

ModelPtr loadModelFromString(const std::string& xml, const std::string& name) {
  installMujocoHandlers();
  // MuJoCo 2.2 loads XML only from files or a VFS; a VFS keeps it in memory.
  // mjVFS holds ~2 MB of names: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw ModelError("cannot create in-memory model file " + name);
  }
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[index]));
  char error[1024] = "";
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof(error));
  } catch (const std::exception& e) {
    mj_deleteVFS(vfs.get());
    throw ModelError("cannot load model '" + name + "': " + e.what());
  }
  mj_deleteVFS(vfs.get());
  if (!m) throw ModelError("cannot load model '" + name + "': " + error);
  return withoutImpossibleContacts(ModelPtr(m));
}

}  // namespace robosim::sim
