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

}  // namespace inkline::geom
