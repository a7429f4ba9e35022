#pragma once
// Per-frame figures written by --stats: milliseconds per stage and counts. Keys are kept in
// insertion order; a dotted key ("faces_dropped.degenerate") nests in the JSON. Later
// issues add keys, never rename them.
#include <string>
#include <utility>
#include <vector>

#include "core/stage_times.h"
#include "core/timer.h"

namespace inkline {

struct FrameStats {
  int frame = 1;
  std::vector<std::pair<std::string, double>> ms;
  std::vector<std::pair<std::string, double>> counts;

  void add_ms(const std::string& key, double v) { ms.emplace_back(key, v); }
  /// Appends a stage's timings, in their order.
  void add_ms(const StageTimes& times) { ms.insert(ms.end(), times.begin(), times.end()); }
  void add_count(const std::string& key, double v) { counts.emplace_back(key, v); }
  /// The value of a key, or `fallback` when absent.
  double get_ms(const std::string& key, double fallback = -1) const;
  double get_count(const std::string& key, double fallback = -1) const;
};

/// The figures of a whole sequence.
struct SequenceStats {
  int frames = 0;            // frames rendered (not those --resume skipped)
  double load_ms = 0.0;      // loading the meshes, once
  double gl_setup_ms = 0.0;  // making the renderers, once
  double total_ms = 0.0;     // the whole run, from the start of the process to the last file
  double frames_ms = 0.0;    // rendering and writing the frames (after load and GL set-up)
  double writing_ms = 0.0;   // of which writing files
  int warmup_frames = 0;     // frames rendered unwritten before the first (--warmup, --hatch-preroll)
  double warmup_ms = 0.0;    // their time (before frames_ms)
  /// Whether each frame was finished on a helper thread while the next was drawn and the one
  /// before written (run_frames): then writing overlaps rendering, and
  /// fps_without_writing is the rate had writing taken no time on the drawing thread.
  bool pipelined = false;
};

/// {"frames": [{"frame": 1, "ms": {…}, "counts": {…}}, …]}, and for a sequence
/// "sequence": {"frames", "total_ms", "load_ms", "gl_setup_ms", "warmup_frames", "warmup_ms",
/// "pipelined" (0 or 1), "fps" (frames per second of rendering and writing, after the warm-up), "fps_without_writing"}.
std::string stats_json(const std::vector<FrameStats>& frames, const SequenceStats* sequence = nullptr);

}  // namespace inkline
