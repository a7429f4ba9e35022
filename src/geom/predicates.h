#pragma once
// Exact 2D predicates on double coordinates, decided by CGAL's
// Exact_predicates_inexact_constructions_kernel. Every combinatorial decision (side,
// crossing, collinearity, overlap) in inkline goes through these; only this file's .cpp
// includes CGAL, so the rest of the tree builds fast.
#include <vector>

#include <glm/glm.hpp>

namespace inkline::geom {

enum class Orientation { Right = -1, Collinear = 0, Left = 1 };  // Left = counter-clockwise

/// Side of c relative to the directed line a -> b (in a y-up frame; in image space, with y
/// down, Left means clockwise on screen).
Orientation orient2d(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c);

/// Whether a, b, c lie exactly on one line.
bool collinear(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c);

/// Whether the closed segments [a, b] and [c, d] share at least one point.
bool segments_intersect(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d);

/// Whether the closed segments cross at a single point interior to both (a proper crossing:
/// no endpoint of one lies on the other).
bool segments_cross_properly(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d);

/// Whether a closed polygon (vertices in order, not repeated at the end) is simple: no two
/// non-adjacent edges meet, adjacent edges meet only at their shared vertex.
bool polygon_is_simple(const std::vector<glm::dvec2>& polygon);

/// Sign (-1, 0, 1) of dot(p - o, q - o), decided exactly: whether p lies behind, level
/// with or ahead of o seen along o -> q.
int dot_sign(glm::dvec2 o, glm::dvec2 p, glm::dvec2 q);

/// Whether the projection of p onto the line through a and b falls strictly between a and b,
/// i.e. dot(p - a, b - a) > 0 and dot(p - b, a - b) > 0, decided exactly. False when a == b.
bool projects_strictly_inside(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b);

/// Whether the projection of p onto the line through a and b falls in the closed range
/// [a, b] (both dot products >= 0, decided exactly).
bool projects_inside_closed(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b);

/// Whether the closed segments [a, b] and [c, d] lie on one line and share a piece of
/// positive length (touching at one point is not an overlap). Degenerate segments never
/// overlap.
bool segments_overlap_collinearly(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d);

}  // namespace inkline::geom
