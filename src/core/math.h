#pragma once
// Small math every stage shares, defined once: π and angle conversions, the distance from a
// point to a segment, arc lengths along a polyline, a median, and points of a cubic Bézier.
// glm and std only.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

inline constexpr double kPi = std::numbers::pi;

/// Degrees to radians, deg · (π / 180): the same double as glm::radians.
constexpr double radians(double deg) { return deg * (kPi / 180.0); }
/// Radians to degrees, rad · 180 / π.
constexpr double degrees(double rad) { return rad * 180.0 / kPi; }

/// Parameter in [0, 1] of the point of segment a–b nearest to p (0 for a zero-length one).
/// The angle between directions u and v [degrees], 0 to 180 (atan2 of |cross| and dot: exact
/// near 0 and 180, where acos of a normalised dot is not).
inline double angle_between_deg(glm::dvec2 u, glm::dvec2 v) {
  return degrees(std::atan2(std::fabs(u.x * v.y - u.y * v.x), glm::dot(u, v)));
}

/// The arc length at each point of a polyline, from 0 at the first.
inline std::vector<double> arc_lengths(const std::vector<glm::dvec2>& points) {
  std::vector<double> s(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i) s[i] = s[i - 1] + glm::length(points[i] - points[i - 1]);
  return s;
}

inline double nearest_on_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = b - a;
  const double dd = glm::dot(d, d);
  return dd > 0.0 ? std::clamp(glm::dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
}

/// The median of values (the mean of the middle two when their count is even; 0 when there
/// are none).
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t h = values.size() / 2;
  return values.size() % 2 ? values[h] : 0.5 * (values[h - 1] + values[h]);
}

/// Distance from p to the closed segment a–b (to a when a == b).
inline double distance_to_segment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  return glm::length(a + (b - a) * nearest_on_segment(p, a, b) - p);
}

/// The point at t of the cubic Bézier with control points p0 … p3 (Bernstein form).
inline glm::dvec2 cubic_point(const glm::dvec2& p0, const glm::dvec2& p1, const glm::dvec2& p2,
                              const glm::dvec2& p3, double t) {
  const double s = 1.0 - t;
  return p0 * (s * s * s) + p1 * (3.0 * s * s * t) + p2 * (3.0 * s * t * t) + p3 * (t * t * t);
}

}  // namespace inkline
