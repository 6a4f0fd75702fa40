#include "sim/model_loader.h"

#include <algorithm>
#include <cstring>
#include <regex>
#include <cstdio>
#include <filesystem>
#include <list>
#include <memory>
#include <mutex>

#include "core/bounded_file.h"
#include "core/install_dirs.h"
#include "sim/finite_model.h"

namespace robosim::sim {
namespace fs = std::filesystem;

namespace {
void throwingError(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }
// MuJoCo 2.2 reads an attribute holding a NaN as absent (its default), with only this warning: the
// model compiled is then not the file's. The load that meets it is refused (nanRefusal).
constexpr const char* kNanWarning = "XML contains a 'NaN'";
thread_local bool t_nan_seen = false;
void printingWarning(const char* msg) {
  if (std::strncmp(msg, kNanWarning, std::strlen(kNanWarning)) == 0) {
    t_nan_seen = true;
    return;
  }
  std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
}

// The element and attribute of the file's first NaN, as a user finds it: "<body name="arm">,
// pos="nan 0 0" (line 3)". A search of the text for the message only: MuJoCo has parsed it.
std::string whereTheNanIs(const std::string& text) {
  static const std::regex attribute(R"(<([A-Za-z_][\w.-]*)([^<>]*?)\s([\w:.-]+)\s*=\s*(["'])([^"'<>]*\bnan\b[^"'<>]*)\4)",
                                    std::regex::icase);
  static const std::regex name(R"(\bname\s*=\s*["']([^"']*)["'])");
  std::smatch m;
  if (!std::regex_search(text, m, attribute)) return "an attribute";
  std::smatch n;
  const std::string before = m[2].str();
  const std::string named = std::regex_search(before, n, name) ? " name=\"" + n[1].str() + "\"" : "";
  const long line = 1 + std::count(text.begin(), text.begin() + m.position(0), '\n');
  return "<" + m[1].str() + named + ">, " + m[3].str() + "=\"" + m[5].str() + "\" (line " + std::to_string(line) + ")";
}

[[noreturn]] void nanRefusal(const std::string& path, const std::string& text) {
  throw ModelError("cannot load model '" + path + "': " + whereTheNanIs(text) + " holds a NaN, which MuJoCo would replace " +
                   "by the attribute's default: every number of a model must be finite");
}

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
// MuJoCo 2.2 gives every mjData a stack for large scenes, 1.26 million numbers (10 MB), which
// mj_makeData allocates and mj_resetData zeroes: a dozen mjData a run (the plant's, each controller
// model's, the reruns') cost more in page faults than the run itself, and fragmented a sweep's heap
// by megabytes a run. robosim's models use at most 90 numbers of it (d->maxuse_stack after
// mj_forward, measured for each file of models/). The stack is sized by the model, 4096 + 64 (nv + 8)^2
// numbers (84 KB for two dofs: below glibc's mmap threshold, so it comes from the heap and is zeroed
// without page faults; a tiny run from Python took half the time), at most 64 K (512 KB), unless the
// file sizes the stack itself (<size nstack=...>). The stack is scratch memory: the results are the
// same, bit for bit.
ModelPtr withSmallStack(ModelPtr m, const std::string& text) {
  const long sized = 4096 + 64L * (m->nv + 8) * (m->nv + 8);
  const int numbers = static_cast<int>(std::min<long>(sized, 1 << 16));
  if (text.find("nstack") == std::string::npos && m->nstack > numbers) m->nstack = numbers;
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

std::string robosimOwnFile(const std::string& relative) {
  const std::string installed = core::installedDataDir();
  const fs::path own_files = installed.empty() ? fs::path(ROBOSIM_SOURCE_DIR) : fs::path(installed);
  std::error_code ec;
  const fs::path in_own = own_files / relative;
  return fs::path(relative).is_relative() && fs::is_regular_file(in_own, ec) ? in_own.string() : std::string();
}

// A relative path is looked up in the working directory, then in robosim's own files: the installed
// share/robosim of an installed robosim (core/install_dirs.h), the source tree of a build tree.
std::string resolveModelPath(const std::string& path) {
  if (path.empty()) throw ModelError("model path is empty");
  if (fs::is_regular_file(path)) return path;
  const std::string installed = core::installedDataDir();
  const fs::path own_files = installed.empty() ? fs::path(ROBOSIM_SOURCE_DIR) : fs::path(installed);
  const fs::path in_own = own_files / path;
  if (fs::path(path).is_relative() && fs::is_regular_file(in_own)) return in_own.string();
  if (fs::exists(path)) throw ModelError("model path is not a regular file: " + path);
  throw ModelError("model file not found: '" + path + "' (looked in the working directory and in " +
                   own_files.string() + ")");
}

namespace {
// The file as it was read, its whole text: a model is compiled again when either differs (a
// modification time can repeat within a clock tick; the text cannot lie).
struct FileStamp {
  std::string path;
  std::string text;
  bool operator==(const FileStamp& o) const { return path == o.path && text == o.text; }
};

// Models larger than this are not kept (their text would be compared at every load).
constexpr std::size_t kMaxCachedFileBytes = 4 << 20;
// No model file of a robot is near this (the NAO's whole MJCF is 30 KB; meshes are files of their own).
constexpr std::size_t kMaxModelFileBytes = 64 << 20;

// A few compiled models, most recently used first. A run loads its plant again for each rerun at
// dt/2 and dt/4, and a test process or a sweep loads one model many times: compiling the XML (its
// built-in textures above all) costs ~40 ms, mj_copyModel of the compiled model ~1 ms.
class ModelCache {
 public:
  ModelPtr copyOf(const FileStamp& stamp) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->first == stamp) {
        entries_.splice(entries_.begin(), entries_, it);
        return ModelPtr(mj_copyModel(nullptr, it->second.get()));
      }
    }
    return nullptr;
  }
  void keep(const FileStamp& stamp, const mjModel* m) {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.emplace_front(stamp, ModelPtr(mj_copyModel(nullptr, m)));
    if (entries_.size() > kEntries) entries_.pop_back();
  }

 private:
  static constexpr size_t kEntries = 8;
  std::mutex mutex_;
  std::list<std::pair<FileStamp, ModelPtr>> entries_;
};

ModelCache& modelCache() {
  static ModelCache cache;
  return cache;
}

// MuJoCo 2.2 does not promise that its XML parser and compiler may run on two threads at once (a
// sweep's workers load their models together): one compilation at a time. Each file is compiled
// once per process, so the lock costs nothing after the first load.
std::mutex& compileMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

ModelPtr loadModel(const std::string& path) {
  installMujocoHandlers();
  const std::string resolved = resolveModelPath(path);
  FileStamp stamp{fs::absolute(resolved).lexically_normal().string(), ""};
  // Read here first, bounded and without blocking (core/bounded_file.h): MuJoCo's own read would wait
  // for ever on a FIFO or /proc/kmsg, and take a 3 GB file whole.
  try {
    stamp.text = core::readBoundedFile(resolved, kMaxModelFileBytes);
  } catch (const core::FileReadError& e) {
    throw ModelError("cannot read model '" + path + "': " + e.what());
  }
  const bool stamped = stamp.text.size() <= kMaxCachedFileBytes;
  if (stamped) {
    if (ModelPtr cached = modelCache().copyOf(stamp)) return cached;
  }
  std::lock_guard<std::mutex> compiling(compileMutex());
  // Another thread may have compiled it while this one waited.
  if (stamped) {
    if (ModelPtr cached = modelCache().copyOf(stamp)) return cached;
  }
  char error[1024] = "";
  mjModel* m = nullptr;
  t_nan_seen = false;
  try {
    m = mj_loadXML(resolved.c_str(), nullptr, error, sizeof(error));
  } catch (const std::exception& e) {
    throw ModelError("cannot load model '" + path + "': " + e.what());
  }
  ModelPtr compiled(m);
  if (t_nan_seen) nanRefusal(path, stamp.text);
  if (!m) throw ModelError("cannot load model '" + path + "': " + error);
  requireFiniteModel(compiled.get(), path);
  ModelPtr model = withSmallStack(withoutImpossibleContacts(std::move(compiled)), stamp.text);
  if (stamped) modelCache().keep(stamp, model.get());
  return model;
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
  std::lock_guard<std::mutex> compiling(compileMutex());
  char error[1024] = "";
  mjModel* m = nullptr;
  t_nan_seen = false;
  try {
    m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof(error));
  } catch (const std::exception& e) {
    mj_deleteVFS(vfs.get());
    throw ModelError("cannot load model '" + name + "': " + e.what());
  }
  mj_deleteVFS(vfs.get());
  ModelPtr compiled(m);
  if (t_nan_seen) nanRefusal(name, xml);
  if (!m) throw ModelError("cannot load model '" + name + "': " + error);
  requireFiniteModel(compiled.get(), name);
  return withSmallStack(withoutImpossibleContacts(std::move(compiled)), xml);
}

}  // namespace robosim::sim
