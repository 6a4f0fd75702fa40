#include "app/output_transaction.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "scenarios/params.h"

namespace robosim::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStage = ".robosim-stage";
constexpr const char* kStageOwner = ".robosim-owner";  // inside the stage: it is robosim's
constexpr const char* kJournal = ".robosim-commit";
constexpr const char* kJournalTmp = ".robosim-commit.tmp";
constexpr const char* kFixedOutputs[] = {"summary.json", "log.csv", "final.png", "rollout.mp4", "report.html"};

std::string reason() { return std::strerror(errno); }

// The tests' fault hook (setFaultHookForTests): consulted before every system call here that
// changes the file system; an errno it returns fails that call, as the system would.
FaultHook g_fault_hook = nullptr;
bool faulted(const char* op) {
  if (!g_fault_hook) return false;
  const int e = g_fault_hook(op);
  if (e == 0) return false;
  errno = e;
  return true;
}
ssize_t sysWrite(int fd, const void* data, size_t n) { return faulted("write") ? -1 : ::write(fd, data, n); }
int sysFsync(int fd) { return faulted("fsync") ? -1 : ::fsync(fd); }
int sysRenameat(int from_dir, const char* from, int to_dir, const char* to) {
  return faulted("rename") ? -1 : ::renameat(from_dir, from, to_dir, to);
}
int sysUnlinkat(int dir, const char* name, int flags) { return faulted("unlink") ? -1 : ::unlinkat(dir, name, flags); }
int sysMkdirat(int dir, const char* name, mode_t mode) { return faulted("mkdir") ? -1 : ::mkdirat(dir, name, mode); }
int sysMkdir(const char* path, mode_t mode) { return faulted("mkdir") ? -1 : ::mkdir(path, mode); }
int sysRmdir(const char* path) { return faulted("rmdir") ? -1 : ::rmdir(path); }
int sysOpenatCreate(int dir, const char* name, int flags, mode_t mode) {
  return faulted("create") ? -1 : ::openat(dir, name, flags, mode);
}

// A closed file descriptor on every path out of a scope.
struct Fd {
  int fd = -1;
  explicit Fd(int f = -1) : fd(f) {}
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
};

// The entry `name` in `dirfd`, not following a link; false if there is none.
bool entryAt(int dirfd, const std::string& name, struct stat& st) {
  return ::fstatat(dirfd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

std::string kindOf(const struct stat& st) {
  if (S_ISLNK(st.st_mode)) return "symbolic link";
  if (S_ISDIR(st.st_mode)) return "folder";
  if (S_ISREG(st.st_mode)) return "file";
  return "special file";
}

[[noreturn]] void notOurs(const std::string& dir, const std::string& name, const struct stat& st) {
  throw scenarios::ParamError("'" + dir + "/" + name + "' is a " + kindOf(st) + " robosim did not make, under a name it keeps for " +
                              "itself; robosim does not follow or remove it: move it away, or choose another --out");
}

// An output's name as a run writes it: one of the fixed files, plots/plot_data.json (the interactive
// plots' data), or plots/<name>.png. A journal or an earlier summary.json is read as untrusted: any
// other name (a path out of the folder) is ignored.
bool isOutputName(const std::string& name) {
  for (const char* f : kFixedOutputs) {
    if (name == f) return true;
  }
  const std::string prefix = "plots/";
  if (name == prefix + "plot_data.json") return true;
  if (name.rfind(prefix, 0) != 0) return false;
  const std::string base = name.substr(prefix.size());
  return base.size() > 4 && base.find('/') == std::string::npos && base.compare(base.size() - 4, 4, ".png") == 0 &&
         base != ".." && base != ".";
}

// Reads a small regular file of the folder (not through a link). Empty optional-like: ok = false.
bool readAt(int dirfd, const std::string& name, std::string& text) {
  // O_NONBLOCK: a FIFO planted under the name must not hold the run (and the lock) in open().
  Fd f(::openat(dirfd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
  if (f.fd < 0) return false;
  struct stat st;
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size > (64 << 20)) return false;
  text.clear();
  char buf[65536];
  for (ssize_t n; (n = ::read(f.fd, buf, sizeof(buf))) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.append(buf, static_cast<size_t>(n));
  }
  return true;
}

// Writes `text` as `name` in `dirfd` (created or truncated, never through a link) and syncs it.
// Throws std::runtime_error "cannot write <shown>: <reason>".
void writeAt(int dirfd, const std::string& name, const std::string& text, const std::string& shown, int extra_flags = 0) {
  Fd f(sysOpenatCreate(dirfd, name.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC | extra_flags, 0644));
  if (f.fd < 0) throw std::runtime_error("cannot write " + shown + ": " + reason());
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = sysWrite(f.fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write " + shown + ": " + reason());
    }
    done += static_cast<size_t>(n);
  }
  if (sysFsync(f.fd) != 0) throw std::runtime_error("cannot write " + shown + ": " + reason());
}

// Removes the folder `name` in `parentfd` and everything in it, not following links (a link in it
// is removed as a link). `last`, if given, is an entry of it removed only after everything else
// was, and the folder only then. Returns false with errno set on the first failure.
bool removeTree(int parentfd, const std::string& name, const char* last = nullptr) {
  const int fd = ::openat(parentfd, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return errno == ENOENT;
  DIR* d = ::fdopendir(fd);
  if (!d) {
    ::close(fd);
    return false;
  }
  bool ok = true;
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n == "." || n == ".." || (last && n == last)) continue;
    struct stat st;
    if (!entryAt(fd, n, st)) continue;
    if (S_ISDIR(st.st_mode)) ok = removeTree(fd, n) && ok;
    else if (sysUnlinkat(fd, n.c_str(), 0) != 0 && errno != ENOENT) ok = false;
  }
  if (ok && last && sysUnlinkat(fd, last, 0) != 0 && errno != ENOENT) ok = false;
  ::closedir(d);  // closes fd
  if (ok && sysUnlinkat(parentfd, name.c_str(), AT_REMOVEDIR) != 0 && errno != ENOENT) ok = false;
  return ok;
}

// Removes the stage, its owner file last: a stage whose removal stopped half-way still says it is
// robosim's, so the next open removes the rest.
bool removeStage(int dirfd) { return removeTree(dirfd, kStage, kStageOwner); }

// The outputs the folder's summary.json lists, when it is a robosim run's: a regular file holding an
// object whose "outputs" is a list (names that are not output names, paths out of the folder, are
// dropped: the file is untrusted). False when there is no such summary.json.
bool listedOutputs(int dirfd, std::vector<std::string>& listed) {
  listed.clear();
  std::string text;
  if (!readAt(dirfd, "summary.json", text)) return false;
  const nlohmann::json summary = nlohmann::json::parse(text, nullptr, false);
  if (!summary.is_object() || !summary.contains("outputs") || !summary["outputs"].is_array()) return false;
  for (const auto& o : summary["outputs"]) {
    if (o.is_string() && isOutputName(o.get<std::string>())) listed.push_back(o.get<std::string>());
  }
  return true;
}

// The entry of output `name` (a fixed file or plots/<file>), not following a link; false if none.
bool outputEntry(int dirfd, const std::string& name, struct stat& st) {
  const size_t slash = name.find('/');
  if (slash == std::string::npos) return entryAt(dirfd, name, st);
  Fd folder(::openat(dirfd, name.substr(0, slash).c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  return folder.fd >= 0 && entryAt(folder.fd, name.substr(slash + 1), st);
}

// Before a run writes anything: the folder holds, under robosim's output names, nothing or one robosim
// run (a summary.json of robosim's and the files it lists). Anything else there is a user's, and a
// run would replace or remove it, so it is refused (ParamError, exit 2), named: a FIFO, a socket or a
// device (opening one blocks), a summary.json that is not robosim's, and a file of an output's name
// that no summary.json lists (final.png of the user's own). Folders of those names are left to
// blockedTargets (exit 4, the rest written). Returns whether there is an earlier run.
bool checkOutputNames(int dirfd, const std::string& dir) {
  const auto refuse = [&dir](const std::string& name, const std::string& what) {
    throw scenarios::ParamError("'" + dir + "/" + name + "' " + what + "; robosim never opens, replaces or removes a file " +
                                "it did not write: move it away, or choose another --out");
  };
  std::vector<std::string> names(std::begin(kFixedOutputs), std::end(kFixedOutputs));
  names.push_back("plots/plot_data.json");
  struct stat st;
  // plots itself: a FIFO or a device there is refused as well (a link or a file is an output failure).
  if (entryAt(dirfd, "plots", st) && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode) && !S_ISLNK(st.st_mode)) {
    refuse("plots", "is a " + kindOf(st) + ", where robosim keeps its plots");
  }
  for (const std::string& name : names) {
    if (outputEntry(dirfd, name, st) && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode) && !S_ISLNK(st.st_mode)) {
      refuse(name, "is a " + kindOf(st) + " (" + (S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISSOCK(st.st_mode) ? "a socket" : "a device") +
                       "), in the place of one of robosim's outputs");
    }
  }
  std::vector<std::string> listed;
  const bool earlier_run = listedOutputs(dirfd, listed);
  if (!earlier_run && entryAt(dirfd, "summary.json", st) && !S_ISDIR(st.st_mode)) {
    refuse("summary.json", S_ISLNK(st.st_mode) ? "is a symbolic link, not a robosim run's summary"
                                               : "is not a robosim run's summary (no list of \"outputs\")");
  }
  for (const std::string& name : names) {
    if (name == "summary.json" || !outputEntry(dirfd, name, st) || S_ISDIR(st.st_mode)) continue;
    if (std::find(listed.begin(), listed.end(), name) == listed.end()) {
      refuse(name, earlier_run ? "is not one of the earlier run's outputs (its summary.json does not list it)"
                               : "is not a robosim run's output (the folder holds no robosim run: no summary.json)");
    }
  }
  return earlier_run;
}

// The earlier run's outputs in the folder: those its summary.json lists that are there (other files,
// a user's in plots/ among them, are not listed, so they stay).
std::vector<std::string> earlierOutputs(int dirfd) {
  std::vector<std::string> listed, outputs;
  listedOutputs(dirfd, listed);
  struct stat st;
  for (const std::string& name : listed) {
    if (outputEntry(dirfd, name, st) && !S_ISDIR(st.st_mode)) outputs.push_back(name);  // a folder of that name is not a run's
  }
  return outputs;
}

// The folder that holds output `name` (the folder itself, or its plots/ folder, made if missing
// and `make`), opened without following a link; -1 with `why` set if it is not a real folder.
int folderOf(int dirfd, const std::string& name, bool make, std::string& base, std::string& why) {
  const size_t slash = name.find('/');
  if (slash == std::string::npos) {
    base = name;
    return ::dup(dirfd);
  }
  const std::string sub = name.substr(0, slash);
  base = name.substr(slash + 1);
  if (make && sysMkdirat(dirfd, sub.c_str(), 0755) != 0 && errno != EEXIST) {
    why = reason();
    return -1;
  }
  const int fd = ::openat(dirfd, sub.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) why = errno == ELOOP || errno == ENOTDIR ? sub + " is not a folder (a link or a file is in the way)" : reason();
  return fd;
}

// Finishes a commit: the journal's files out of the stage into place, the earlier run's others
// removed; summary.json first out and last in. Idempotent: a file already moved is not in the
// stage any more and is left alone, so a killed roll-forward is finished by running it again.
// Returns "" or the errors (the journal then stays, for the next run to finish).
std::string rollForward(int dirfd, const std::string& dir, const std::vector<std::string>& install,
                        const std::vector<std::string>& remove) {
  Fd stage(::openat(dirfd, kStage, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  struct stat st;
  const auto staged = [&](const std::string& f) { return stage.fd >= 0 && entryAt(stage.fd, f, st); };
  // The first failure stops it (the journal stays): nothing after it may run on a partial state.
  const bool new_summary = staged("summary.json");
  if (new_summary && sysUnlinkat(dirfd, "summary.json", 0) != 0 && errno != ENOENT) {
    return "cannot replace " + dir + "/summary.json: " + reason();
  }
  for (const std::string& r : remove) {
    if (r == "summary.json" || std::find(install.begin(), install.end(), r) != install.end()) continue;
    std::string base, why;
    Fd folder(folderOf(dirfd, r, false, base, why));
    if (folder.fd < 0 || (entryAt(folder.fd, base, st) && S_ISDIR(st.st_mode))) continue;  // not a run's file
    if (sysUnlinkat(folder.fd, base.c_str(), 0) != 0 && errno != ENOENT) {
      return "cannot remove the earlier run's " + dir + "/" + r + ": " + reason();
    }
  }
  const auto move = [&](const std::string& f) -> std::string {
    if (!staged(f)) return "";  // moved already
    std::string base, why;
    Fd folder(folderOf(dirfd, f, true, base, why));
    if (folder.fd < 0) return "cannot write " + dir + "/" + f + ": " + why;
    if (sysRenameat(stage.fd, f.c_str(), folder.fd, base.c_str()) != 0) return "cannot write " + dir + "/" + f + ": " + reason();
    if (sysFsync(folder.fd) != 0) return "cannot write " + dir + "/" + f + ": " + reason();
    return "";
  };
  for (const std::string& f : install) {
    if (f == "summary.json") continue;
    if (std::string e = move(f); !e.empty()) return e;
  }
  sysUnlinkat(dirfd, "plots", AT_REMOVEDIR);  // the earlier run's plots/, if nothing is left in it (else it stays)
  // summary.json last, over a complete set.
  if (new_summary) {
    if (std::string e = move("summary.json"); !e.empty()) return e;
  }
  if (sysFsync(dirfd) != 0) return "cannot write " + dir + ": " + reason();
  if (sysUnlinkat(dirfd, kJournal, 0) != 0 && errno != ENOENT) return "cannot remove " + dir + "/" + kJournal + ": " + reason();
  sysFsync(dirfd);
  removeStage(dirfd);
  return "";
}

// Makes the output folder one component at a time, as given (a/n1/../n2 makes a, a/n1 and
// a/n1/../n2), and returns the folders it made, outermost first. An entry that exists — a
// dangling link included — is never made, so never removed again either.
std::vector<fs::path> makeFolders(const fs::path& dir) {
  std::vector<fs::path> created;
  fs::path at;
  for (const fs::path& part : dir) {
    at /= part;
    struct stat st;
    if (::lstat(at.c_str(), &st) == 0) continue;
    if (errno != ENOENT || sysMkdir(at.c_str(), 0777) != 0) {
      const std::string why = reason();
      for (auto it = created.rbegin(); it != created.rend(); ++it) sysRmdir(it->c_str());
      throw scenarios::ParamError("cannot create output folder '" + dir.string() + "': " + why);
    }
    created.push_back(at);
  }
  return created;
}

// Removes folders a refused run made, innermost first, and only empty ones (rmdir), so nothing
// another process put there is lost.
void removeFolders(const std::vector<fs::path>& created) {
  for (auto it = created.rbegin(); it != created.rend(); ++it) sysRmdir(it->c_str());
}

}  // namespace

void OutputTransaction::recover(int dirfd, const std::string& dir) {
  struct stat st;
  if (entryAt(dirfd, kJournal, st)) {
    if (!S_ISREG(st.st_mode)) notOurs(dir, kJournal, st);
    std::string text;
    const nlohmann::json j = readAt(dirfd, kJournal, text) ? nlohmann::json::parse(text, nullptr, false) : nlohmann::json();
    std::vector<std::string> install, remove;
    const auto names = [&j](const char* key, std::vector<std::string>& out) {
      if (!j.is_object() || !j.contains(key) || !j[key].is_array()) return false;
      for (const auto& n : j[key]) {
        if (n.is_string() && isOutputName(n.get<std::string>())) out.push_back(n.get<std::string>());
      }
      return true;
    };
    if (!names("install", install) || !names("remove", remove)) {
      throw scenarios::ParamError("'" + dir + "/" + kJournal + "' is not a journal robosim can read (a commit was " +
                                  "interrupted and the journal damaged): remove it and " + kStage +
                                  " to keep the files as they are");
    }
    const std::string errors = rollForward(dirfd, dir, install, remove);
    if (!errors.empty()) {
      throw scenarios::ParamError("cannot finish the interrupted commit of the earlier run in '" + dir + "': " + errors);
    }
  }
  if (entryAt(dirfd, kJournalTmp, st)) {  // a journal being written: that run never committed
    if (!S_ISREG(st.st_mode)) notOurs(dir, kJournalTmp, st);
    sysUnlinkat(dirfd, kJournalTmp, 0);
  }
  if (entryAt(dirfd, kStage, st)) {  // a stage no journal names: that run never committed
    if (!S_ISDIR(st.st_mode)) notOurs(dir, kStage, st);
    Fd stage(::openat(dirfd, kStage, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    struct stat owner;
    const bool ours = stage.fd >= 0 && entryAt(stage.fd, kStageOwner, owner);
    // Made but killed before its owner file: empty, so rmdir removes it; anything else is not ours.
    if (ours ? !removeStage(dirfd) : sysUnlinkat(dirfd, kStage, AT_REMOVEDIR) != 0) notOurs(dir, kStage, st);
  }
}

OutputTransaction::OutputTransaction(fs::path dir, bool wait) : dir_(std::move(dir)) {
  created_ = makeFolders(dir_);
  bool staged = false;
  try {
    dirfd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirfd_ < 0) throw scenarios::ParamError("cannot open output folder '" + dir_.string() + "': " + reason());
    lock_ = std::make_unique<OutputLock>(dirfd_, dir_.string(), wait);
    recover(dirfd_, dir_.string());
    earlier_run_ = checkOutputNames(dirfd_, dir_.string());
    // The stage, with a file written and synced in it: the folder is writable, and the reason known if not.
    if (sysMkdirat(dirfd_, kStage, 0755) != 0) {
      throw scenarios::ParamError("output folder '" + dir_.string() + "' is not writable: " + reason());
    }
    staged = true;
    Fd stage(::openat(dirfd_, kStage, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    try {
      if (stage.fd < 0) throw std::runtime_error(reason());
      writeAt(stage.fd, kStageOwner, std::to_string(::getpid()) + "\n", "the staging folder", O_EXCL);
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      throw scenarios::ParamError("output folder '" + dir_.string() + "' is not writable: " + what.substr(what.rfind(": ") + 2));
    }
    stage_ = dir_ / kStage;
  } catch (...) {
    if (staged) removeStage(dirfd_);
    // A folder this run made holds nothing of anyone else's: its lock file goes too, so the folder can.
    if (!created_.empty() && lock_) sysUnlinkat(dirfd_, ".robosim.lock", 0);
    lock_.reset();
    if (dirfd_ >= 0) ::close(dirfd_);
    dirfd_ = -1;
    removeFolders(created_);
    throw;
  }
}

OutputTransaction::~OutputTransaction() {
  if (!done_) abort();
  lock_.reset();
  if (dirfd_ >= 0) ::close(dirfd_);
}

void OutputTransaction::writeStaged(const std::string& name, const std::string& text) const {
  Fd stage(::openat(dirfd_, kStage, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  if (stage.fd < 0) throw std::runtime_error("cannot write " + (dir_ / name).string() + ": " + reason());
  writeAt(stage.fd, name, text, (dir_ / name).string());
}

std::vector<std::string> OutputTransaction::blockedTargets(std::vector<std::string>& files) const {
  std::vector<std::string> blocked;
  std::vector<std::string> kept;
  for (const std::string& f : files) {
    std::string base, why;
    Fd folder(folderOf(dirfd_, f, false, base, why));
    struct stat st;
    const bool folder_ok = folder.fd >= 0 || why.find("not a folder") == std::string::npos;
    if (!folder_ok) {
      blocked.push_back("cannot write " + (dir_ / f).string() + ": " + why);
    } else if (folder.fd >= 0 && entryAt(folder.fd, base, st) && S_ISDIR(st.st_mode)) {
      blocked.push_back("cannot write " + (dir_ / f).string() + ": a folder of that name is in the way");
    } else {
      kept.push_back(f);
    }
  }
  files = kept;
  return blocked;
}

std::string OutputTransaction::commit(const std::vector<std::string>& files) {
  done_ = true;
  const std::string dir = dir_.string();
  const std::vector<std::string> remove = earlierOutputs(dirfd_);
  try {
    // The staged files on disk before the journal names them.
    Fd stage(::openat(dirfd_, kStage, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (stage.fd < 0) throw std::runtime_error("cannot open the staging folder " + stage_.string() + ": " + reason());
    for (const std::string& f : files) {
      Fd file(::openat(stage.fd, f.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
      if (file.fd < 0 || sysFsync(file.fd) != 0) throw std::runtime_error("cannot write " + dir + "/" + f + ": " + reason());
    }
    struct stat st;
    if (entryAt(stage.fd, "plots", st)) {
      Fd plots(::openat(stage.fd, "plots", O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
      if (plots.fd >= 0) sysFsync(plots.fd);
    }
    if (sysFsync(stage.fd) != 0) throw std::runtime_error("cannot write " + stage_.string() + ": " + reason());
    // The commit point: the journal, synced, renamed into place.
    const nlohmann::json journal = {{"install", files}, {"remove", remove}};
    writeAt(dirfd_, kJournalTmp, journal.dump(1) + "\n", dir + "/" + kJournalTmp, O_EXCL);
    if (sysRenameat(dirfd_, kJournalTmp, dirfd_, kJournal) != 0) {
      throw std::runtime_error("cannot write " + dir + "/" + kJournal + ": " + reason());
    }
    sysFsync(dirfd_);
  } catch (const std::exception& e) {
    // Not committed: the earlier run stays as it was.
    sysUnlinkat(dirfd_, kJournalTmp, 0);
    abort();
    return std::string(e.what()) + " (nothing was replaced: the folder holds the earlier run)";
  }
  return rollForward(dirfd_, dir, files, remove);
}

void OutputTransaction::abort() {
  done_ = true;
  if (dirfd_ < 0) return;
  removeStage(dirfd_);
  if (!created_.empty() && lock_) sysUnlinkat(dirfd_, ".robosim.lock", 0);
  lock_.reset();
  ::close(dirfd_);
  dirfd_ = -1;
  removeFolders(created_);
}

void setFaultHookForTests(FaultHook hook) { g_fault_hook = hook; }

}  // namespace robosim::app
