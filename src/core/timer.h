#pragma once
// Wall-clock milliseconds, for the stages' timings (steady clock).
#include <chrono>

namespace inkline {

/// Milliseconds since construction or the last restart().
class Timer {
 public:
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  }
  void restart() { t0_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace inkline
