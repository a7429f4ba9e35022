#pragma once
// Every pixel a line segment passes through (Amanatides & Woo 1987), in order.
#include <cmath>
#include <cstdlib>

#include <glm/glm.hpp>

namespace inkline::geom {

/// Calls f(x, y) for each pixel [x, x+1) × [y, y+1) that the segment a -> b passes through,
/// from a's pixel to b's; a pixel the segment only touches at a corner may be left out.
/// Exactly 1 + |Δx| + |Δy| calls, Δ between the end pixels, so it always terminates.
template <class F>
void walk_pixels(glm::dvec2 a, glm::dvec2 b, F&& f) {
  int x = int(std::floor(a.x)), y = int(std::floor(a.y));
  const int xe = int(std::floor(b.x)), ye = int(std::floor(b.y));
  const glm::dvec2 d = b - a;
  const int sx = d.x > 0.0 ? 1 : -1, sy = d.y > 0.0 ? 1 : -1;
  // Parameter along a -> b of the next vertical / horizontal pixel border, and its step.
  double tx = d.x != 0.0 ? ((sx > 0 ? x + 1 : x) - a.x) / d.x : INFINITY;
  double ty = d.y != 0.0 ? ((sy > 0 ? y + 1 : y) - a.y) / d.y : INFINITY;
  const double dtx = d.x != 0.0 ? 1.0 / std::fabs(d.x) : INFINITY;
  const double dty = d.y != 0.0 ? 1.0 / std::fabs(d.y) : INFINITY;
  f(x, y);
  for (int k = std::abs(xe - x) + std::abs(ye - y); k > 0; --k) {
    if ((tx < ty && x != xe) || y == ye) x += sx, tx += dtx;
    else y += sy, ty += dty;
    f(x, y);
  }
}

}  // namespace inkline::geom
