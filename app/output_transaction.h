// The output folder of one run as a transaction. Opening it creates the folder (remembering the
// folders it made), proves it writable, takes its lock (output_lock.h) and clears the staging
// folders of killed runs; the run writes its files into stage(); commit() replaces the earlier
// run's outputs with the staged ones; abort() — also the destructor of one never committed —
// removes the staging folder and the folders opening made, so a refused run leaves nothing. Every
// exit path of a run goes through one of them (app/cli.cc).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/output_lock.h"

namespace robosim::app {

class OutputTransaction {
 public:
  // Throws scenarios::ParamError (exit code 2): the folder cannot be made or written, or another
  // run holds it (wait = false; wait = true blocks until it is free). Nothing is left then.
  OutputTransaction(std::filesystem::path dir, bool wait);
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // The staging folder (<dir>/.staging-<pid>), made on the first call; empty, with the reason in
  // `error`, if it cannot be.
  std::filesystem::path stage(std::string& error);
  // Into place: the earlier run's outputs go (the fixed files and the plots its summary.json
  // lists; a user's own files stay), then each staged file (relative to the stage) is renamed into
  // the folder. Returns the errors ("" if none); `files` keeps the ones moved. The lock stays
  // until release() or the destructor: summary.json and report.html are written after.
  std::string commit(std::vector<std::string>& files);
  // A refused run: the staging folder and the folders opening made are removed, the lock released.
  void abort();
  // The end of a committed run: the lock released.
  void release() { lock_.reset(); }

  // `text` into <dir>/<name> through a temporary file and a rename. Throws std::runtime_error.
  void writeAtomically(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> created_;  // folders opening made, outermost first
  std::unique_ptr<OutputLock> lock_;
  std::filesystem::path stage_;
  bool committed_ = false;
};

}  // namespace robosim::app
