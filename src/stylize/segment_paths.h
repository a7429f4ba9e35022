#pragma once
// Paths of one segment each: what the stylize stage draws until linking (src/link/) hands
// it FrameResult::paths, and a simple input for tests.
#include <vector>

#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"

namespace inkline {

/// One open two-point path per segment (a -> b, depths za, zb), its kind, and its mesh
/// from g.edge_mesh (0 when g has no entry for the edge).
std::vector<Path> segment_paths(const std::vector<Segment>& segments, const MeshGeometry& g);

}  // namespace inkline
