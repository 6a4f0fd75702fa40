#include "app/output_transaction.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "scenarios/params.h"

namespace robosim::app {

namespace fs = std::filesystem;

namespace {

// Removes folders a refused run created, innermost first; only empty ones (fs::remove does not
// remove a folder with something in it), so nothing another process put there is lost.
void removeCreatedFolders(const std::vector<fs::path>& created) {
  std::error_code ec;
  for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);
}

// Creates the output folder and proves it writable, before anything is computed. Returns the
// folders it created, outermost first, so that a run refused afterwards can remove them again.
std::vector<fs::path> prepareOutDir(const fs::path& dir) {
  std::vector<fs::path> created;
  for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty() && !fs::exists(p); p = p.parent_path()) {
    created.insert(created.begin(), p);
    if (p == p.parent_path()) break;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    removeCreatedFolders(created);
    throw scenarios::ParamError("cannot create output folder '" + dir.string() + "': " + (ec ? ec.message() : "not a directory"));
  }
  // A file written and flushed through the system calls, so the reason of a failure is known.
  const fs::path probe = dir / ".robosim-write-probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const bool wrote = fd >= 0 && ::write(fd, "x", 1) == 1 && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  fs::remove(probe, ec);
  if (!wrote) {
    removeCreatedFolders(created);
    throw scenarios::ParamError("output folder '" + dir.string() + "' is not writable: " + std::strerror(err));
  }
  return created;
}

// Removes outputs of an earlier run that this run does not rewrite, so a folder never mixes two runs:
// the fixed files, and the plots the earlier run's summary.json lists as its own (other files in
// plots/, a user's, stay).
void removeStaleOutputs(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> plots;
  if (fs::is_regular_file(dir / "summary.json", ec)) try {
    std::ifstream f(dir / "summary.json");
    const nlohmann::json previous = nlohmann::json::parse(f, nullptr, false);
    if (previous.is_object() && previous.contains("outputs") && previous["outputs"].is_array()) {
      for (const auto& o : previous["outputs"]) {
        if (!o.is_string()) continue;
        const fs::path p = o.get<std::string>();
        // Only plain names under plots/: a hand-edited summary cannot point outside the folder.
        if (p.parent_path() == "plots" && p.extension() == ".png" && p.filename() != "..") plots.push_back(dir / p);
      }
    }
  } catch (const std::exception&) {
    // An unreadable earlier summary: its plots stay (they may not be ours).
  }
  for (const char* f : {"summary.json", "log.csv", "final.png", "rollout.mp4", "report.html"}) fs::remove(dir / f, ec);
  for (const fs::path& p : plots) fs::remove(p, ec);
}

}  // namespace

OutputTransaction::OutputTransaction(fs::path dir, bool wait) : dir_(std::move(dir)) {
  created_ = prepareOutDir(dir_);
  try {
    lock_ = std::make_unique<OutputLock>(dir_.string(), wait);
  } catch (...) {
    removeCreatedFolders(created_);
    throw;
  }
  // Staging folders of runs that were killed (the lock is ours: no run is using them).
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    if (e.path().filename().string().rfind(".staging-", 0) == 0) fs::remove_all(e.path(), ec);
  }
}

OutputTransaction::~OutputTransaction() {
  if (!committed_) abort();
}

fs::path OutputTransaction::stage(std::string& error) {
  if (stage_.empty()) {
    const fs::path s = dir_ / (".staging-" + std::to_string(::getpid()));
    std::error_code ec;
    fs::create_directories(s, ec);
    if (ec) {
      error = "cannot create " + s.string() + ": " + ec.message();
      return {};
    }
    stage_ = s;
  }
  return stage_;
}

std::string OutputTransaction::commit(std::vector<std::string>& files) {
  committed_ = true;
  removeStaleOutputs(dir_);
  // Each file by rename (atomic on one file system): the folder holds the earlier run's files until
  // the new ones are complete.
  std::string errors;
  std::vector<std::string> moved;
  for (const std::string& f : files) {
    std::error_code ec;
    fs::create_directories((dir_ / f).parent_path(), ec);
    fs::rename(stage_ / f, dir_ / f, ec);
    if (ec) {
      errors += (errors.empty() ? "" : "; ") + ("cannot write " + (dir_ / f).string() + ": " + ec.message());
    } else {
      moved.push_back(f);
    }
  }
  files = moved;
  if (!stage_.empty()) {
    std::error_code ec;
    fs::remove_all(stage_, ec);
  }
  return errors;
}

void OutputTransaction::abort() {
  committed_ = true;  // once
  if (!stage_.empty()) {
    std::error_code ec;
    fs::remove_all(stage_, ec);
  }
  // A folder this run made holds nothing of anyone else's: its lock file goes too, so the folder can.
  if (!created_.empty() && lock_) {
    std::error_code ec;
    fs::remove(dir_ / ".robosim.lock", ec);
  }
  lock_.reset();
  removeCreatedFolders(created_);
}

void OutputTransaction::writeAtomically(const std::string& name, const std::string& text) const {
  const fs::path path = dir_ / name;
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    f.flush();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path.string());
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
}

}  // namespace robosim::app
