#pragma once
// Hidden lines (--hidden): the occluded segments chained into paths, less what falls on a
// visible line on paper (docs/pipeline.md, "Hidden lines").
#include <vector>

#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"

namespace inkline {

struct HiddenPaths {
  std::vector<Path> paths;
  double length_px = 0.0;               // of the paths kept [output px]
  double dropped_on_visible_px = 0.0;   // length left out: on a visible line, or too short [output px]
};

/// Chains the hidden segments as found (chain_segments: ends joined at a mesh vertex or at
/// one point, nothing moved), then leaves out every part of a path within
/// tol::kHiddenOnVisiblePx of a segment of the visible paths (exactly: each piece minus its
/// intersections with the capsules round the visible segments, found through a grid), and
/// then the pieces left shorter than tol::kHiddenMinPiecePx. A path cut into parts gives
/// one path per part (a closed one cut once becomes one open path from the cut round to it);
/// points and depths of what is kept are the chained ones or on their pieces. Deterministic.
HiddenPaths hidden_paths(const std::vector<Segment>& hidden, const MeshGeometry& g,
                         const std::vector<Path>& visible, double max_angle_deg = 45.0);

/// The parameter interval [lo, hi] ⊂ [0, 1] of the piece p + u (q − p) within r of the
/// segment [a, b] (a capsule is convex, so it is one interval); false when none or when
/// p == q.
bool capsule_interval(glm::dvec2 p, glm::dvec2 q, glm::dvec2 a, glm::dvec2 b, double r, double& lo,
                      double& hi);

}  // namespace inkline
