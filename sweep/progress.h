// The sweep's progress on stderr: on a terminal one line redrawn in place (runs done, runs/s, ETA,
// failures so far), otherwise one line per tenth of the runs, nothing with --quiet.
#pragma once

#include <chrono>
#include <string>

namespace robosim::sweep {

class Progress {
 public:
  enum class Mode { kTerminal, kLines, kQuiet };
  Progress(long total, long already_done, Mode mode);
  // A run finished; failed: it failed its checks, its simulation or its input.
  void advance(bool failed);
  // The last line (a newline after the terminal's bar).
  void finish(const std::string& how);
  static Mode modeFor(bool quiet);  // kTerminal when stderr is a terminal

 private:
  std::string line() const;
  long total_, done_, failed_ = 0, started_with_;
  Mode mode_;
  int tenths_shown_ = 0;
  std::chrono::steady_clock::time_point t0_, last_draw_;
};

}  // namespace robosim::sweep
