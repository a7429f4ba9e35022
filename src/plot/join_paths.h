#pragma once
// Plotter mode, step 3: paths joined end to end.
#include <cstddef>
#include <vector>

#include "plot/polyline.h"

namespace inkline::plot {

struct Joined {
  std::vector<Polyline> paths;
  size_t joins = 0;  // pairs of ends joined
};

/// Joins paths whose ends lie within tol_px (closed ones, first point == last, are left
/// alone): every pair of ends of different paths within tol_px, nearest first (ties by the
/// ends' indices, 2 × path + 0 for its first point, 1 for its last), is joined when both
/// ends are still free and the two paths are not yet one chain. A chain is then drawn from
/// its lowest-indexed path with a free end, each path reversed where needed; ends that
/// differ are bridged by a straight pen-down piece (at most tol_px long). Paths no join
/// touches keep their place and direction; a chain takes the place of its first path.
Joined join_paths(const std::vector<Polyline>& paths, double tol_px);

}  // namespace inkline::plot
