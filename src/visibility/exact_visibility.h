#pragma once
// Exact object-space visibility of feature edges: the reference the ID-image method
// (hybrid paper §5.1) is measured against (docs/accuracy.md).
#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "core/segment.h"
#include "options/visibility_options.h"

namespace inkline {

struct ExactVisibilityStats {
  size_t occluders = 0;        // projected, near-clipped faces of non-zero image area
  size_t candidate_tests = 0;  // (edge, occluder) pairs examined
  size_t intervals = 0;        // sub-intervals decided by a depth test
};

/// For every feature edge: its visible parameter intervals, computed in object space.
/// The edge is clipped to the near and far planes and to the image [0, W] × [0, H]
/// (output px); every face except the edge's own is projected (clipped to the near plane);
/// the edge is split wherever it crosses a projected face boundary or pierces a face's
/// plane (crossing decisions by exact predicates, src/geom/predicates.h), and each piece is
/// visible when no face strictly covering its midpoint in the image lies in front of the
/// edge there (by more than tol::kExactDepthRel). Adjacent visible pieces are merged.
/// Segments are in output px, in the edge's direction; neighbours are the other feature
/// edges sharing a vertex with the edge. Zero-length pieces (an edge seen exactly end-on)
/// give no segment. Deterministic; never returns NaN coordinates for finite input.
std::vector<Segment> exact_visibility(const MeshGeometry& g, const Camera& cam,
                                      const std::vector<FeatureEdge>& features,
                                      const ExactVisibilityOptions& opt = {},
                                      ExactVisibilityStats* stats = nullptr);

}  // namespace inkline
