#pragma once
// Visible segments from the ID reference image (hybrid paper §5.1).
#include <vector>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "core/segment.h"
#include "raster/id_image.h"
#include "options/visibility_options.h"

namespace inkline {

struct VisibleSegments {
  std::vector<Segment> segments;
  size_t edges_in_L = 0;  // feature edges that contributed at least one pixel
};

/// Builds the list L of feature edges present in the ID image, scan-converts each along its
/// image-space projection (clipped to the near/far planes and the image), and records each
/// run of samples where the edge shows up as a segment. Segment ends lie half a sample step
/// beyond the outermost visible samples (or on the edge's end / clip point), in output px.
VisibleSegments visible_segments(const IdImage& img, const MeshGeometry& g, const Camera& cam,
                                 const std::vector<FeatureEdge>& features,
                                 const VisibilityOptions& opt = {});

}  // namespace inkline
