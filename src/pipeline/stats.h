#pragma once
// Per-frame figures written by --stats: milliseconds per stage and counts. Keys are kept in
// insertion order; a dotted key ("faces_dropped.degenerate") nests in the JSON. Later
// issues add keys, never rename them.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace inkline {

struct FrameStats {
  int frame = 1;
  std::vector<std::pair<std::string, double>> ms;
  std::vector<std::pair<std::string, double>> counts;

  void add_ms(const std::string& key, double v) { ms.emplace_back(key, v); }
  void add_count(const std::string& key, double v) { counts.emplace_back(key, v); }
  /// The value of a key, or `fallback` when absent.
  double get_ms(const std::string& key, double fallback = -1) const;
  double get_count(const std::string& key, double fallback = -1) const;
};

/// {"frames": [{"frame": 1, "ms": {…}, "counts": {…}}, …]}
std::string stats_json(const std::vector<FrameStats>& frames);

/// Milliseconds since construction (steady clock).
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
