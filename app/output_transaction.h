// The output folder of one run as a transaction, so that a folder holds one whole run at every
// instant: the earlier one until the new one is complete, then the new one.
//
// Opening it makes the folder (remembering each folder it made), takes its lock (output_lock.h),
// finishes or discards what a killed run left (recover()), and makes the staging folder
// <dir>/.robosim-stage, which proves the folder writable. The run writes every output into the
// stage, summary.json and report.html included. commit() then writes the journal
// <dir>/.robosim-commit, naming the files to install and the earlier run's files that go — once it
// is there (an atomic rename of a synced file) the new run is the folder's — and renames the
// staged files into place, summary.json first out and last in, so that whenever a summary.json is
// there, it and every file it lists are one run's. A run killed during those renames leaves the
// journal, and the next open finishes them. abort() — also the destructor of one never committed —
// removes the stage and the folders opening made: a refused run leaves nothing.
//
// Nothing it writes follows a symbolic link it did not make: every file is opened, renamed and
// removed relative to the folder's descriptor with O_NOFOLLOW / AT_SYMLINK_NOFOLLOW, and an entry of
// its own name that is not its own (a link planted as .robosim.lock) is refused, not followed.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/output_lock.h"

namespace robosim::app {

// For the fault-injection test only: called with the operation ("write", "fsync", "rename",
// "unlink", "mkdir", "rmdir", "create") before each system call of the transaction that changes
// the file system; returning an errno fails that call with it, ending the process is a crash.
using FaultHook = int (*)(const char* op);
void setFaultHookForTests(FaultHook hook);

class OutputTransaction {
 public:
  // Throws scenarios::ParamError (exit code 2): the folder cannot be made or written, another run
  // holds it (wait = false; wait = true blocks until it is free), or an entry of robosim's own names
  // there is not robosim's. Nothing is left then (folders it made are removed again).
  OutputTransaction(std::filesystem::path dir, bool wait);
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // The staging folder, <dir>/.robosim-stage: outputs are written there by path.
  const std::filesystem::path& stage() const { return stage_; }
  // The folder held a run when it was opened (a summary.json): a new run whose outputs could not
  // all be written does not replace it (cli.cc aborts instead).
  bool holdsEarlierRun() const { return earlier_run_; }
  // `text` as the staged file `name`, synced. Throws std::runtime_error naming <dir>/<name> (the
  // file the user will see) and the system's reason.
  void writeStaged(const std::string& name, const std::string& text) const;
  // Takes out of `files` (outputs relative to the stage) those that cannot go into place — a
  // folder of the same name is there, or plots/ is not a folder — and returns why, one message each
  // naming the file. Called before summary.json is written, so that it lists what the folder will hold.
  std::vector<std::string> blockedTargets(std::vector<std::string>& files) const;
  // Into place: the staged `files` (relative to the stage; summary.json among them) replace the
  // earlier run's outputs (the fixed files and the plots its summary.json lists; a user's own files
  // stay). Returns "" or the errors; the lock stays until release() or the destructor.
  std::string commit(const std::vector<std::string>& files);
  // A refused run, or one whose outputs could not be written over an earlier run: the stage and the
  // folders opening made are removed, the lock released; the earlier run stays as it was.
  void abort();
  // The end of a committed run: the lock released.
  void release() { lock_.reset(); }

  // Finishes a commit whose journal is in the folder `dirfd` (a run killed while renaming) and
  // removes a staging folder no journal names (a run killed before its commit). Called by the
  // constructor under the lock. Throws scenarios::ParamError when an entry of robosim's names is
  // not robosim's (a symbolic link, a file where its folder would be).
  static void recover(int dirfd, const std::string& dir_name);

 private:
  std::filesystem::path dir_;
  int dirfd_ = -1;
  std::vector<std::filesystem::path> created_;  // folders opening made, outermost first
  std::unique_ptr<OutputLock> lock_;
  std::filesystem::path stage_;
  bool earlier_run_ = false;
  bool done_ = false;
};

}  // namespace robosim::app
