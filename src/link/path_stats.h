#pragma once
// Figures of a set of paths, for --stats and for comparing the linking modes.
#include <cstddef>
#include <vector>

#include "core/path.h"

namespace inkline {

struct PathStats {
  size_t paths = 0;
  size_t closed_paths = 0;
  size_t zigzags = 0;             // direction reversals (see count_zigzags)
  double median_length_px = 0.0;  // median path length (0 without paths) [output px]
  double max_length_px = 0.0;     // longest path [output px]
};

/// Default window and angle of a zig-zag (issue 3): a reversal sharper than 90° within 2 px.
struct ZigzagOptions {
  double window_px = 2.0;   // [output px] of path length
  double angle_deg = 90.0;  // [degrees] of turning
};

/// Length of a path [output px], the closing piece included when closed.
double path_length(const Path& p);

/// Counts the direction reversals of a path: a vertex is a reversal when the piece arriving
/// at it and some piece leaving it at most opt.window_px of path length later (measured
/// from the vertex to that piece's start) turn by more than opt.angle_deg; consecutive
/// reversal vertices closer than the window count once. Closed paths wrap around.
size_t count_zigzags(const Path& p, const ZigzagOptions& opt = {});

/// Counts, lengths and zig-zags of a set of paths.
PathStats path_stats(const std::vector<Path>& paths, const ZigzagOptions& opt = {});

}  // namespace inkline
