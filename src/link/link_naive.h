#pragma once
// The straw man of Bourdev §2.1, kept to measure the hybrid linking against: chain
// adjacent feature edges in object space, with no image-space correction.
#include <vector>

#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"

namespace inkline {

/// Chains segments along object-space adjacency: consecutive segments of one edge, and at
/// each mesh vertex the segment ends facing it (the first segment of each edge faces v0,
/// the last faces v1), paired in edge order whatever the angle between them. No overlap
/// correction, no angle test, no image-space search; the only image-space guard is that
/// ends more than max_gap_px apart are not joined (a hidden stretch lies between them, and
/// the straw man's frame buffer would have hidden it). Unless join_kinds, ends of different
/// kinds of line are not paired. Paths as link_segments gives them.
std::vector<Path> link_naive(const std::vector<Segment>& segments, const MeshGeometry& g,
                             double max_gap_px = 2.0, bool join_kinds = false);

}  // namespace inkline
