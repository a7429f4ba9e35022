#pragma once
// Parametric clipping of segments, shared by the visibility stages.
#include <algorithm>
#include <utility>

#include <glm/glm.hpp>

namespace inkline::geom {

/// Clips the parameter range [t0, t1] of a segment to the half-space d >= 0, where d is
/// linear along it (d0 at t = 0, d1 at t = 1; e.g. z + w for OpenGL's near plane).
/// Returns false when nothing is left.
inline bool clip_half_space(double d0, double d1, double& t0, double& t1) {
  if (d0 < 0 && d1 < 0) return false;
  if (d0 >= 0 && d1 >= 0) return true;
  const double t = d0 / (d0 - d1);
  if (d0 < 0) t0 = std::max(t0, t);
  else t1 = std::min(t1, t);
  return t0 <= t1;
}

/// Liang–Barsky: clips the parameter range [s0, s1] of p0 -> p1 to the box [lo, hi].
/// Returns false when nothing is left.
inline bool clip_box(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 lo, glm::dvec2 hi, double& s0,
                     double& s1) {
  const glm::dvec2 d = p1 - p0;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (p0[k] < lo[k] || p0[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - p0[k]) / d[k], b = (hi[k] - p0[k]) / d[k];
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
  }
  return s0 <= s1;
}

}  // namespace inkline::geom
