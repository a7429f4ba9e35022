#include "geom/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <cmath>

namespace inkline::geom {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;

P pt(glm::dvec2 v) { return P(v.x, v.y); }

// The sign of (p − o)·(q − o), the angle at o: CGAL::angle(p, o, q), with a static filter in
// front of CGAL's. Each of the two differences and two products rounds once and the sum once,
// so the double result lies within 4u(|x| + |y|) of the exact one (u = 2^−53, x and y the
// rounded products); 2^−50 (8u) covers that and the rounding of the bound itself. Past the
// bound the double's sign is the exact sign; inside it, or where the products may have lost
// bits below the normal range (or are not finite), CGAL's interval then exact arithmetic decide.
int angle_sign(glm::dvec2 p, glm::dvec2 o, glm::dvec2 q) {
  if (p == o || q == o) return 0;  // a zero vector: the dot is exactly 0 (ends that meet)
  const double ax = p.x - o.x, ay = p.y - o.y, bx = q.x - o.x, by = q.y - o.y;
  const double x = ax * bx, y = ay * by, d = x + y;
  const double magnitude = std::fabs(x) + std::fabs(y);
  constexpr double kRelativeBound = 0x1p-50;
  constexpr double kSmallest = 0x1p-960;  // far above the subnormals: relative bounds hold
  if (magnitude > kSmallest && magnitude < INFINITY) {
    const double bound = kRelativeBound * magnitude;
    if (d > bound) return 1;
    if (d < -bound) return -1;
  }
  switch (CGAL::angle(pt(p), pt(o), pt(q))) {
    case CGAL::ACUTE: return 1;
    case CGAL::OBTUSE: return -1;
    default: return 0;
  }
}

}  // namespace

Orientation orient2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  switch (CGAL::orientation(pt(a), pt(b), pt(c))) {
    case CGAL::LEFT_TURN: return Orientation::Left;
    case CGAL::RIGHT_TURN: return Orientation::Right;
    default: return Orientation::Collinear;
  }
}

bool collinear(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return CGAL::collinear(pt(a), pt(b), pt(c));
}

bool segments_intersect(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  return CGAL::do_intersect(K::Segment_2(pt(a), pt(b)), K::Segment_2(pt(c), pt(d)));
}

bool segments_cross_properly(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  const auto o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const auto o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  return o1 != Orientation::Collinear && o2 != Orientation::Collinear && o1 != o2 &&
         o3 != Orientation::Collinear && o4 != Orientation::Collinear && o3 != o4;
}

bool polygon_is_simple(const std::vector<glm::dvec2>& polygon) {
  if (polygon.size() < 3) return false;
  std::vector<P> pts;
  pts.reserve(polygon.size());
  for (auto v : polygon) pts.push_back(pt(v));
  return CGAL::is_simple_2(pts.begin(), pts.end(), K());
}

int dot_sign(glm::dvec2 o, glm::dvec2 p, glm::dvec2 q) { return angle_sign(p, o, q); }

bool projects_strictly_inside(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  if (a == b) return false;
  return angle_sign(p, a, b) > 0 && angle_sign(p, b, a) > 0;
}

bool projects_inside_closed(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  return angle_sign(p, a, b) >= 0 && angle_sign(p, b, a) >= 0;
}

bool segments_overlap_collinearly(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
  if (a == b || c == d) return false;
  if (!CGAL::collinear(pt(a), pt(b), pt(c)) || !CGAL::collinear(pt(a), pt(b), pt(d))) return false;
  // On one line: the pieces share positive length when an endpoint of one lies strictly
  // inside the other, or when both have the same two endpoints.
  return projects_strictly_inside(c, a, b) || projects_strictly_inside(d, a, b) ||
         projects_strictly_inside(a, c, d) || projects_strictly_inside(b, c, d) ||
         (a == c && b == d) || (a == d && b == c);
}

}  // namespace inkline::geom
