#include "stylize/clean_outline.h"

#include <iterator>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "core/tolerances.h"
#include "geom/predicates.h"

namespace inkline {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_2;
using Polygon = CGAL::Polygon_2<K>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<K>;
using PolygonSet = CGAL::Polygon_set_2<K>;


void push_unique(std::vector<glm::dvec2>& out, glm::dvec2 p) {
  if (out.empty() || glm::length(out.back() - p) >= tol::kSamePointPx) out.push_back(p);
}

std::vector<glm::dvec2> to_glm(const Polygon& poly) {
  std::vector<glm::dvec2> out;
  for (auto v = poly.vertices_begin(); v != poly.vertices_end(); ++v)
    push_unique(out, {CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  while (out.size() > 1 && glm::length(out.back() - out.front()) < tol::kSamePointPx) out.pop_back();
  return out;
}

void clean_range(const std::vector<glm::dvec2>& left, const std::vector<glm::dvec2>& right,
                 size_t first, size_t last, int depth,
                 std::vector<std::vector<glm::dvec2>>& out) {
  const std::vector<glm::dvec2> l(left.begin() + first, left.begin() + last + 1);
  const std::vector<glm::dvec2> r(right.begin() + first, right.begin() + last + 1);
  std::vector<glm::dvec2> outline = outline_polygon(l, r);
  if (outline.size() >= 3 && geom::polygon_is_simple(outline)) {
    out.push_back(std::move(outline));
    return;
  }

  // The union of the strip's triangles.
  std::vector<Polygon> triangles;
  auto add = [&](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    const Point pts[3] = {Point(a.x, a.y), Point(b.x, b.y), Point(c.x, c.y)};
    const CGAL::Orientation o = CGAL::orientation(pts[0], pts[1], pts[2]);
    if (o == CGAL::COLLINEAR) return;  // a zero-area triangle adds nothing
    Polygon t(pts, pts + 3);
    if (o == CGAL::CLOCKWISE) t.reverse_orientation();
    triangles.push_back(std::move(t));
  };
  for (size_t i = 0; i + 1 < l.size(); ++i) {
    add(l[i], r[i], l[i + 1]);
    add(r[i], l[i + 1], r[i + 1]);
  }
  if (triangles.empty()) return;
  PolygonSet set;
  set.join(triangles.begin(), triangles.end());
  std::vector<PolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));

  bool holes = false;
  for (const auto& p : pieces) holes = holes || p.number_of_holes() > 0;
  if (holes && last - first >= 2 && depth < tol::kCleanMaxSplitDepth) {
    const size_t mid = (first + last) / 2;  // halves share the middle rib
    clean_range(left, right, first, mid, depth + 1, out);
    clean_range(left, right, mid, last, depth + 1, out);
    return;
  }
  for (const auto& p : pieces) {
    std::vector<glm::dvec2> poly = to_glm(p.outer_boundary());
    if (poly.size() >= 3) out.push_back(std::move(poly));
  }
}

}  // namespace

std::vector<glm::dvec2> outline_polygon(const std::vector<glm::dvec2>& left,
                                        const std::vector<glm::dvec2>& right) {
  std::vector<glm::dvec2> out;
  out.reserve(left.size() + right.size());
  for (const glm::dvec2& p : left) push_unique(out, p);
  for (size_t i = right.size(); i-- > 0;) push_unique(out, right[i]);
  while (out.size() > 1 && glm::length(out.back() - out.front()) < tol::kSamePointPx) out.pop_back();
  return out;
}

std::vector<std::vector<glm::dvec2>> clean_outline(const std::vector<glm::dvec2>& left,
                                                   const std::vector<glm::dvec2>& right) {
  std::vector<std::vector<glm::dvec2>> out;
  if (left.size() < 2 || left.size() != right.size()) return out;
  clean_range(left, right, 0, left.size() - 1, 0, out);
  return out;
}

}  // namespace inkline
