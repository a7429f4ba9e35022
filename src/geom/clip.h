#pragma once
// Clipping, shared by the visibility stages: parametric clipping of segments to half-spaces
// and boxes, and an edge clipped to the view volume with perspective-correct parameters.
#include <algorithm>
#include <optional>
#include <utility>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/tolerances.h"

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

/// An edge clipped to the view volume's near and far planes and to w > tol::kMinClipW (in
/// front of the eye), then projected to image space.
struct ClippedEdge {
  double t0 = 0.0, t1 = 1.0;  // the part left, as edge parameters (0 at the first end)
  glm::dvec4 q0{0.0}, q1{0.0};  // its ends in clip space
  glm::dvec3 p0{0.0}, p1{0.0};  // its ends in image space: x, y [px], NDC depth

  /// The edge parameter of the point at s along p0 -> p1 (0 at p0, 1 at p1): screen
  /// positions interpolate linearly in 1/w, so t is perspective-correct.
  double edge_t(double s) const {
    const double num = s * q0.w, den = s * q0.w + (1.0 - s) * q1.w;
    return t0 + (t1 - t0) * (den != 0.0 ? num / den : s);
  }
  /// The inverse: the screen parameter s of edge parameter t.
  double screen_s(double t) const {
    const double u = (t - t0) / (t1 - t0);
    const double den = (1.0 - u) * q0.w + u * q1.w;
    return den != 0.0 ? u * q1.w / den : u;
  }
};

/// Clips the edge with clip-space ends c0, c1 (-w <= z <= w and w > tol::kMinClipW; for an
/// orthographic camera w = 1 throughout) and projects what is left into an image of
/// width × height. Nothing when no part of it is in front of the eye between the planes.
inline std::optional<ClippedEdge> clip_edge(const glm::dvec4& c0, const glm::dvec4& c1,
                                            double width, double height) {
  ClippedEdge e;
  if (!clip_half_space(c0.z + c0.w, c1.z + c1.w, e.t0, e.t1) ||
      !clip_half_space(c0.w - c0.z, c1.w - c1.z, e.t0, e.t1) ||
      !clip_half_space(c0.w - tol::kMinClipW, c1.w - tol::kMinClipW, e.t0, e.t1))
    return std::nullopt;
  e.q0 = c0 + (c1 - c0) * e.t0;
  e.q1 = c0 + (c1 - c0) * e.t1;
  e.p0 = clip_to_image(e.q0, width, height);
  e.p1 = clip_to_image(e.q1, width, height);
  return e;
}

}  // namespace inkline::geom
