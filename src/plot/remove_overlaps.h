#pragma once
// Plotter mode, step 2: collinear overlapping pieces drawn once.
#include <cstddef>
#include <vector>

#include "plot/polyline.h"

namespace inkline::plot {

struct Overlaps {
  std::vector<Polyline> paths;  // what is left, cut where a piece was taken out
  size_t pieces = 0;            // segments that lost some or all of their length
  double removed_px = 0.0;      // the length taken out [output px]
};

/// Takes out of each segment, in order (paths in order, segments along each), every piece
/// that lies on a segment kept before it: on one line and sharing a piece of positive
/// length, decided exactly (geom::segments_overlap_collinearly). What is left of a segment is
/// bounded by its own and the earlier segments' endpoints, so no coordinate is computed and
/// what is kept never overlaps collinearly either. Candidates are the pairs of segments that
/// share a cell of a grid about two median segment lengths wide, not all pairs.
/// A path is cut where a piece is taken out of its middle. A path of one repeated point (a
/// dot) is kept as it is.
Overlaps remove_overlaps(const std::vector<Polyline>& paths);

}  // namespace inkline::plot
