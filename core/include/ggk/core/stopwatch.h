#pragma once
/// \file
/// Wall-clock timing for summaries and result tables: the one timing helper of ggk.

#include <chrono>

namespace ggk {

/// Measures wall-clock time from construction (or the last Restart) on the monotonic clock.
class Stopwatch {
 public:
  Stopwatch() : started_(std::chrono::steady_clock::now()) {}
  void Restart() { started_ = std::chrono::steady_clock::now(); }
  double ElapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_)
        .count();
  }
  double ElapsedSeconds() const { return ElapsedMs() / 1000.0; }

 private:
  std::chrono::steady_clock::time_point started_;
};

}  // namespace ggk
