#pragma once
// The linking stage as render_frame runs it: visible segments -> paths, in either mode.
#include <cstddef>
#include <vector>

#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"
#include "core/stroke.h"
#include "options/link_options.h"
#include "raster/id_image.h"

namespace inkline {

struct LinkedPaths {
  std::vector<Path> paths;
  size_t merged = 0;      // CorrectedSegments::merged (0 in naive mode)
  size_t eliminated = 0;  // CorrectedSegments::eliminated + absorbed (0 in naive mode)
  size_t absorbed = 0;    // AbsorbedSegments::absorbed (0 in naive mode)
  size_t absorbed_paths = 0;  // paths removed by absorb_parasite_paths (0 in naive mode)
};

/// Hybrid mode with an ID image: correct_overlaps, absorb_parasites, link_segments and
/// absorb_parasite_paths. Hybrid mode without one (img == nullptr: the segments come from
/// object space, exact visibility): chain_segments, which moves and drops nothing, since the
/// corrections exist for the ID image's noise. Naive mode: link_naive on the segments as
/// they are.
LinkedPaths make_paths(const std::vector<Segment>& segments, const MeshGeometry& g,
                       const IdImage* img, const std::vector<FeatureEdge>& features,
                       const LinkOptions& opt = {});

/// A colour for path i, for inspecting the linking (--color-paths): hues a golden angle
/// apart, so neighbouring indices differ, at full opacity and a value readable on white.
Rgba path_colour(size_t i);

/// One plain stroke per path (closed paths closed) of pen width width_px; with
/// smooth_px > 0, cubic Béziers within smooth_px of the path's polyline (fit_beziers).
std::vector<Stroke> path_strokes(const std::vector<Path>& paths, double width_px,
                                 double smooth_px = 0.0);

}  // namespace inkline
