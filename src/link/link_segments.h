#pragma once
// Linking visible segments into paths (hybrid paper §5.3, CHECK-MATCH of Figure 5).
#include <vector>

#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"
#include "options/link_options.h"
#include "raster/id_image.h"

namespace inkline {

/// Links segments (overlap-corrected: correct_overlaps) into paths. For each segment end,
/// the opt.search_px × opt.search_px square of ID pixels around it names the candidate
/// edges (feature k of the image is MeshGeometry edge features[k].edge); each segment of a
/// candidate edge is tried through its end nearest to this one with CHECK-MATCH:
/// - rejected when already linked to this segment (at either end);
/// - rejected when the angle θ between the two directions of travel is >= opt.max_angle_deg;
/// - linked when the two do not overlap (neither end projects strictly inside the other
///   segment, decided exactly), the ends are at most opt.max_gap_px apart, and θ is no
///   larger than the angle of the current link at either end, which it then replaces.
/// Ties on θ go to the nearer end; two runs of one edge have θ = 0. Departure (ID image
/// only): an end that stops at most tol::kLinkVertexSlackPx short of its edge's end may be
/// met from there, and ends at one shared mesh vertex meet there (D = 0); the path then
/// passes through that point (docs/pipeline.md, "Linking").
/// Segments whose link was replaced ("divorced") get up to opt.second_chance_rounds more
/// tries once every end was tried. Chains that close on themselves come out as closed
/// paths. Segments of different scene meshes (g.edge_mesh) are never linked.
/// Without an ID image (img == nullptr: segments given directly, as in the unit tests; the
/// exact mode's segments are chained by chain_segments instead, see make_paths), the
/// candidates of an end are the segments with an end within opt.max_gap_px of it. Deterministic: segments are tried
/// in input order.
std::vector<Path> link_segments(const std::vector<Segment>& segments, const MeshGeometry& g,
                                const IdImage* img, const std::vector<FeatureEdge>& features,
                                const LinkOptions& opt = {});

}  // namespace inkline
