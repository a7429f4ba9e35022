#pragma once
// Hidden lines (--hidden): the occluded parts of feature edges, as the complement of what the
// visibility stage found visible (docs/pipeline.md, "Hidden lines").
#include <vector>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "core/segment.h"
#include "raster/id_image.h"

namespace inkline {

/// For each edge of `edges`: the part of it in front of the eye between the near and far
/// planes and inside the image [0, W] × [0, H] (output px), minus its visible segments
/// (`visible`, of either visibility mode, matched by Segment::edge; their edge parameters
/// ta, tb say where they are), as segments in the edge's direction, by edge then position.
/// Each hidden segment ends exactly at the edge's (clipped) end or where a visible segment
/// of it ends, with its edge parameter and NDC depth; no neighbours. Pieces shorter than
/// tol::kHiddenMinLengthPx (an edge seen end-on, a sliver between two visible runs) give
/// none. Deterministic; finite for finite input.
std::vector<Segment> hidden_segments(const MeshGeometry& g, const Camera& cam,
                                     const std::vector<FeatureEdge>& edges,
                                     const std::vector<Segment>& visible);

/// The ID image's hidden segments that it confirms: those where, at some ID px along the
/// segment, the face the image shows there (or one of the faces of the feature edge drawn
/// there) covers the edge's point on the ray through it and lies in front of it (by more
/// than tol::kExactDepthRel of the near–far range along the ray): exact visibility's test,
/// against the one face the image names. Others are dropped as the image's noise: at grazing
/// angles the polygon offset loses an edge for a few px to faces round a silhouette that do
/// not hide it, and the scan reads those px as hidden.
std::vector<Segment> confirmed_hidden(std::vector<Segment> hidden, const IdImage& img, const MeshGeometry& g,
                                      const Camera& cam, const std::vector<FeatureEdge>& features);

}  // namespace inkline
