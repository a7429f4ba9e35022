#pragma once
// The plain data the plotter steps hand each other: polylines in output px, grouped by pen.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "core/frame.h"
#include "core/stroke.h"

namespace inkline::plot {

/// A pen-down path: the pen goes down at front(), follows the points, lifts at back()
/// [output px]. Closed paths repeat their first point at the end.
using Polyline = std::vector<glm::dvec2>;

/// A pen: what a plotter swaps to draw another colour or width.
struct Pen {
  Rgba color;          // alpha always 1
  double width = 1.0;  // [output px]
};

inline bool same_pen(const Pen& a, const Pen& b) {
  return a.color.r == b.color.r && a.color.g == b.color.g && a.color.b == b.color.b && a.width == b.width;
}

struct PenPaths {
  Pen pen;
  LayerKind kind = LayerKind::Lines;  // the kind of the first layer it drew for
  std::vector<Polyline> paths;
};

/// Distance between two points, without overflow for huge coordinates [output px].
inline double distance(glm::dvec2 a, glm::dvec2 b) {
  const double dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  return dx < 1e150 && dy < 1e150 ? std::sqrt(dx * dx + dy * dy) : std::hypot(dx, dy);
}

/// Length of a polyline [output px].
double polyline_length(const Polyline& p);

}  // namespace inkline::plot
