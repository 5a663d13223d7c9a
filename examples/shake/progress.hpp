#pragma once
// A progress bar on stderr (only when stderr is a terminal): cycles done, elapsed time and
// the estimated time remaining.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace shake {

class Progress {
 public:
  Progress(std::string label, double total, bool enabled = true)
      : label_(std::move(label)), total_(total), enabled_(enabled && ::isatty(2) == 1),
        start_(std::chrono::steady_clock::now()) {}
  ~Progress() { finish(); }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void update(double done) {
    if (!enabled_) return;
    const double now = elapsed();
    if (now - last_ < 0.25 && done < total_) return;
    last_ = now;
    const double frac = total_ > 0 ? std::min(1.0, done / total_) : 1.0;
    const int width = 30, filled = static_cast<int>(frac * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    const double left = frac > 0 ? now * (1 - frac) / frac : 0.0;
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
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  double last_ = -1.0;
};

}  // namespace shake
