#include "sweep/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace robosim::sweep {

Progress::Progress(long total, long already_done, Mode mode)
    : total_(total), done_(already_done), started_with_(already_done), mode_(mode), t0_(std::chrono::steady_clock::now()) {
  last_draw_ = t0_ - std::chrono::seconds(1);
  tenths_shown_ = total_ > 0 ? static_cast<int>(10 * done_ / total_) : 10;
}

Progress::Mode Progress::modeFor(bool quiet) {
  if (quiet) return Mode::kQuiet;
  return isatty(STDERR_FILENO) ? Mode::kTerminal : Mode::kLines;
}

std::string Progress::line() const {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double rate = s > 0 ? (done_ - started_with_) / s : 0;
  char eta[32] = "?";
  if (rate > 0) std::snprintf(eta, sizeof(eta), "%.0f s", (total_ - done_) / rate);
  char buf[200];
  std::snprintf(buf, sizeof(buf), "%ld/%ld runs, %.1f runs/s, ETA %s, %ld failed", done_, total_, rate, eta, failed_);
  return buf;
}

void Progress::advance(bool failed) {
  ++done_;
  failed_ += failed ? 1 : 0;
  if (mode_ == Mode::kTerminal) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ < std::chrono::milliseconds(100) && done_ < total_) return;
    last_draw_ = now;
    const int width = 30, filled = total_ > 0 ? static_cast<int>(width * done_ / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %s\033[K", std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                 line().c_str());
    std::fflush(stderr);
  } else if (mode_ == Mode::kLines) {
    const int tenths = total_ > 0 ? static_cast<int>(10 * done_ / total_) : 10;
    if (tenths > tenths_shown_) {
      tenths_shown_ = tenths;
      std::fprintf(stderr, "sweep: %d %%: %s\n", 10 * tenths, line().c_str());
    }
  }
}

void Progress::finish(const std::string& how) {
  if (mode_ == Mode::kQuiet) return;
  if (mode_ == Mode::kTerminal) std::fprintf(stderr, "\n");
  std::fprintf(stderr, "sweep: %s: %s\n", how.c_str(), line().c_str());
}

}  // namespace robosim::sweep
