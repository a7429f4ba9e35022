#pragma once
// Edge classification, brute force over all edges (hybrid paper §2; docs/design.md definitions).
#include <vector>

#include "core/camera.h"
#include "core/edge_kind.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "options/detect_options.h"

namespace inkline {

struct DetectedEdges {
  std::vector<FeatureEdge> features;  // the edges of the selected kinds, by edge index
  size_t silhouette = 0, border = 0, crease = 0;  // counts of every kind, selected or not
};

/// Classifies every edge for this camera: silhouette (front face next to back face),
/// border (one face), crease (two front faces whose normals differ by more than the crease
/// angle). Faces exactly edge-on (dot = 0) count as back-facing, so every edge has one
/// defined kind or none.
DetectedEdges detect_edges(const MeshGeometry& g, const Camera& cam,
                           const DetectOptions& opt = {});

}  // namespace inkline
