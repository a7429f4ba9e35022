#pragma once
// Outline polygons of a stroke strip, and (--clean-outlines) their simple form by CGAL 2D
// Boolean operations. Plain glm interface: only clean_outline.cpp includes CGAL.
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

/// The outline of a strip of ribs: left[0..n-1] then right[n-1..0] (left[i] = p_i + r_i,
/// right[i] = p_i - r_i), consecutive repeated points (a tip where the width is 0) and a
/// repeated closing point dropped. left and right have the same size.
std::vector<glm::dvec2> outline_polygon(const std::vector<glm::dvec2>& left,
                                        const std::vector<glm::dvec2>& right);

/// The region the strip covers, as simple polygons (no self-overlap at sharp turns, no
/// touching at the seam of a closed line): the outline itself when it is already simple
/// (geom::polygon_is_simple), otherwise the union (CGAL Polygon_set_2, exact constructions)
/// of the strip's triangles (left_i, right_i, left_i+1), (right_i, left_i+1, right_i+1) —
/// the triangle strip the paper draws. A union with holes (a stroke that closes on itself)
/// is split into two halves at the middle rib, recursively, so that every piece is one
/// contour without holes. Fewer than 2 ribs give nothing.
std::vector<std::vector<glm::dvec2>> clean_outline(const std::vector<glm::dvec2>& left,
                                                   const std::vector<glm::dvec2>& right);

}  // namespace inkline
