#pragma once
// The progress line of a sequence on stderr: frames done of the total, frames per second and
// the time left, redrawn in place. Shown only when stderr is a terminal and not --quiet.
#include <string>

#include "core/timer.h"

namespace inkline {

class Progress {
 public:
  /// total: frames to render (with a warm-up's); shown: whether to draw at all (a terminal, not --quiet).
  Progress(int total, bool shown);
  ~Progress();  // ends the line when it was drawn
  /// One more frame is done (rendered and written, or skipped by --resume).
  void frame_done();
  /// The line as drawn after `done` frames in `seconds`: "  37/120 frames  245.3 fps  0.3 s left".
  static std::string line(int done, int total, double seconds);

 private:
  int total_, done_ = 0;
  bool shown_;
  Timer timer_;
  double last_drawn_ms_ = -1.0;
};

/// Whether stderr is a terminal.
bool stderr_is_terminal();

}  // namespace inkline
