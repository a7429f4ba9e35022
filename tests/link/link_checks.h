#pragma once
// Checks shared by the linking tests: coverage between segments and paths, and overlaps
// between paths.
#include <vector>

#include "core/path.h"
#include "core/segment.h"

namespace inkline::test {

/// A silhouette segment a -> b of the given edge (edge parameters 0 -> 1, no neighbours).
Segment segment(glm::dvec2 a, glm::dvec2 b, uint32_t edge);

/// The pieces of a path as point pairs (the closing piece included when closed).
std::vector<std::pair<glm::dvec2, glm::dvec2>> pieces(const Path& p);

/// Largest distance from a point of the segments (sampled every 0.25 px) to the nearest
/// path, and the reverse [output px].
double max_distance(const std::vector<Segment>& segs, const std::vector<Path>& paths);
double max_distance(const std::vector<Path>& paths, const std::vector<Segment>& segs);

/// Longest overlap between pieces of two different paths [output px]. exact: pieces on one
/// line sharing positive length (geom::segments_overlap_collinearly, CGAL). Otherwise:
/// pieces less than parallel_deg apart whose projections overlap, over the stretch of that
/// overlap where they are within 1 px of each other.
double longest_overlap(const std::vector<Path>& paths, bool exact, double parallel_deg = 10.0);

}  // namespace inkline::test
