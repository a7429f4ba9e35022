#pragma once
// A uniform grid over a bounded set of points, for the plotter steps' neighbour searches:
// cell coordinates of a point and the cells a segment passes through. Coordinates are taken
// relative to the box's corner and the grid has at most kMaxSide cells a side, so that huge
// coordinates never overflow a cell index.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

#include "geom/pixel_walk.h"

namespace inkline::plot {

struct GridFrame {
  static constexpr int kMaxSide = 1 << 16;
  glm::dvec2 lo{0.0};
  double cell = 1.0;  // [output px]
  int side_x = 1, side_y = 1;

  /// A grid over [lo, hi] of cells about `want` wide (more when the box would need more than
  /// kMaxSide cells a side).
  static GridFrame over(glm::dvec2 lo, glm::dvec2 hi, double want) {
    GridFrame g;
    g.lo = lo;
    const glm::dvec2 ext = hi - lo;
    const double big = std::max(ext.x, ext.y);
    g.cell = std::max({want, big / double(kMaxSide - 2), 1e-300});
    if (!std::isfinite(g.cell)) g.cell = std::numeric_limits<double>::max();
    g.side_x = std::clamp(int(ext.x / g.cell) + 1, 1, kMaxSide);
    g.side_y = std::clamp(int(ext.y / g.cell) + 1, 1, kMaxSide);
    return g;
  }
  /// The cell of a point, clamped into the grid.
  glm::ivec2 cell_of(glm::dvec2 p) const {
    const glm::dvec2 q = (p - lo) / cell;
    return {std::clamp(int(std::clamp(q.x, -1.0, double(kMaxSide))), 0, side_x - 1),
            std::clamp(int(std::clamp(q.y, -1.0, double(kMaxSide))), 0, side_y - 1)};
  }
  int64_t key(glm::ivec2 c) const { return int64_t(c.y) * side_x + c.x; }
  /// Calls f(cell key) for every cell the segment a -> b passes through.
  template <class F>
  void walk(glm::dvec2 a, glm::dvec2 b, F&& f) const {
    const glm::dvec2 qa = glm::clamp((a - lo) / cell, glm::dvec2(0.0), glm::dvec2(side_x - 1e-9, side_y - 1e-9));
    const glm::dvec2 qb = glm::clamp((b - lo) / cell, glm::dvec2(0.0), glm::dvec2(side_x - 1e-9, side_y - 1e-9));
    geom::walk_pixels(qa, qb, [&](int x, int y) {
      f(key({std::clamp(x, 0, side_x - 1), std::clamp(y, 0, side_y - 1)}));
    });
  }
};

}  // namespace inkline::plot
