#include "geom/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

namespace inkline::geom {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;

P pt(glm::dvec2 v) { return P(v.x, v.y); }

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

int dot_sign(glm::dvec2 o, glm::dvec2 p, glm::dvec2 q) {
  switch (CGAL::angle(pt(p), pt(o), pt(q))) {
    case CGAL::ACUTE: return 1;
    case CGAL::OBTUSE: return -1;
    default: return 0;
  }
}

bool projects_strictly_inside(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  if (a == b) return false;
  return CGAL::angle(pt(p), pt(a), pt(b)) == CGAL::ACUTE &&
         CGAL::angle(pt(p), pt(b), pt(a)) == CGAL::ACUTE;
}

bool projects_inside_closed(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  return CGAL::angle(pt(p), pt(a), pt(b)) != CGAL::OBTUSE &&
         CGAL::angle(pt(p), pt(b), pt(a)) != CGAL::OBTUSE;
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
