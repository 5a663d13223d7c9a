#pragma once
// Progress on stderr: cycles done, elapsed time and the estimated time remaining. On a
// terminal a bar redrawn in place (every 0.25 s); into a log (stderr not a terminal) one
// line every `log_interval` seconds, so that a long run in a batch job shows it is alive.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace shake {

class Progress {
 public:
  static constexpr double log_interval = 10.0;  ///< seconds between lines into a log

  Progress(std::string label, double total, bool enabled = true)
      : label_(std::move(label)), total_(total), enabled_(enabled), tty_(::isatty(2) == 1),
        start_(std::chrono::steady_clock::now()) {}
  ~Progress() { finish(); }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void update(double done) {
    if (!enabled_) return;
    const double now = elapsed();
    if (now - last_ < (tty_ ? 0.25 : log_interval) && (done < total_ || !tty_)) return;
    last_ = now;
    const double frac = total_ > 0 ? std::min(1.0, done / total_) : 1.0;
    const double left = frac > 0 ? now * (1 - frac) / frac : 0.0;
    if (!tty_) {
      std::fprintf(stderr, "%s: %.0f/%.0f cycles, %.0f s elapsed, ~%.0f s left\n", label_.c_str(),
                   done, total_, now, left);
      return;
    }
    const int width = 30, filled = static_cast<int>(frac * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %.0f/%.0f cycles, %.0f s elapsed, ~%.0f s left   ",
                 label_.c_str(), bar.c_str(), done, total_, now, left);
    std::fflush(stderr);
    shown_ = true;
  }

  void finish() {
    if (enabled_ && shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  std::string label_;
  double total_;
  bool enabled_;
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  double last_ = 0.0;  // into a log: the first line after log_interval seconds
};

}  // namespace shake
