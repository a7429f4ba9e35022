#pragma once
// The silhouette image of the pen-and-ink paper (§3(2), Fig. 3c): the frame's visible
// silhouette and crease lines, as they are drawn, rasterized at the output resolution so
// that hatching strokes stop where they meet them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/stroke.h"
#include "core/tolerances.h"

namespace inkline {

struct SilhouetteImage {
  int width = 0, height = 0;   // [output px]
  std::vector<uint8_t> line;   // 1 where a line passes through the pixel (closed square)

  /// Outside the image counts as a line (strokes stop at the image border).
  bool at(int x, int y) const {
    return x < 0 || y < 0 || x >= width || y >= height || line[size_t(y) * size_t(width) + size_t(x)];
  }
};

/// Calls f(i, j) for every pixel (i, j) whose closed square [i, i+1] × [j, j+1] meets the
/// segment a–b (a conservative supercover), column by column, pixels outside
/// [−1, width] × [−1, height] left out. Stops and returns false as soon as f returns false.
template <class F>
bool for_each_supercover_pixel(glm::dvec2 a, glm::dvec2 b, int width, int height, F&& f);

/// Marks every pixel whose closed square [i, i+1] × [j, j+1] meets the segment a–b
/// (a conservative supercover: a curve that meets the segment meets a marked pixel).
void mark_segment(SilhouetteImage& img, glm::dvec2 a, glm::dvec2 b);

/// A stroke's centreline as a polyline: cubic Béziers flattened into `pieces` chords each;
/// closed strokes repeat their first point at the end.
std::vector<glm::dvec2> stroke_polyline(const Stroke& s, int pieces = tol::kFlattenCubicChords);

/// The silhouette image of the given line strokes (their centrelines), width × height px.
SilhouetteImage silhouette_image(const std::vector<Stroke>& lines, int width, int height);

template <class F>
bool for_each_supercover_pixel(glm::dvec2 a, glm::dvec2 b, int width, int height, F&& f) {
  constexpr double kBoundaryEps = tol::kSupercoverSlackPx;
  if (a.x > b.x) std::swap(a, b);
  const int i0 = std::max(int(std::floor(a.x - kBoundaryEps)), -1);
  const int i1 = std::min(int(std::floor(b.x + kBoundaryEps)), width);
  const double dx = b.x - a.x;
  for (int i = i0; i <= i1; ++i) {
    // The part of the segment inside the column [i, i+1] (slightly widened).
    const double xa = std::max(a.x, i - kBoundaryEps), xb = std::min(b.x, i + 1 + kBoundaryEps);
    if (xa > xb) continue;
    double ya = dx > 0 ? a.y + (b.y - a.y) * (xa - a.x) / dx : a.y;
    double yb = dx > 0 ? a.y + (b.y - a.y) * (xb - a.x) / dx : b.y;
    if (ya > yb) std::swap(ya, yb);
    const int j0 = std::max(int(std::floor(ya - kBoundaryEps)), -1);
    const int j1 = std::min(int(std::floor(yb + kBoundaryEps)), height);
    for (int j = j0; j <= j1; ++j)
      if (!f(i, j)) return false;
  }
  return true;
}

}  // namespace inkline
