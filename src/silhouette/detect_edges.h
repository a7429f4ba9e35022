#pragma once
// Edge classification (hybrid paper §2; docs/design.md definitions): brute force over all
// edges, or Markosian et al.'s randomized search that starts from last frame's silhouettes.
#include <cstdint>
#include <vector>

#include "core/camera.h"
#include "core/edge_kind.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "options/detect_options.h"

namespace inkline {

struct DetectedEdges {
  std::vector<FeatureEdge> features;  // the edges of the selected kinds, by edge index
  size_t silhouette = 0, border = 0, crease = 0;  // counts of every kind found, selected or not
  std::vector<uint32_t> silhouette_edges;  // every silhouette edge found, by index (next frame's start)
  size_t edges_tested = 0;                 // edges classified, each once (n_edges: brute force)
  /// With opt.hidden and creases among opt.kinds: the sharp edges between two back faces
  /// (normals differing by more than the crease angle; of no kind above), by index, as
  /// EdgeKind::Crease. They are never drawn visible (nor in the ID image); their occluded
  /// parts are hidden lines, so that a cube's back edges are drawn hidden.
  std::vector<FeatureEdge> sharp;
};

/// The seed of a frame's random edges: its number mixed with a constant, so that a run
/// repeated gives the same edges.
uint64_t detect_seed(int frame_number);

/// Classifies the edges for this camera: silhouette (front face next to back face), border
/// (one face), crease (two front faces whose normals differ by more than the crease angle).
/// Faces exactly edge-on (dot = 0) count as back-facing, so every edge has one defined kind
/// or none.
///
/// opt.method Brute, or no previous_silhouette (a still, a first frame): every edge is
/// tested. Random with previous_silhouette (last frame's silhouette_edges): the border
/// edges and the crease candidates (the prefix of g.edge_index.by_sharpness; so borders
/// and creases are exactly the brute force's), every previous edge and a share
/// opt.random_fraction of all edges drawn with SplitMix64(seed) are tested, and from every
/// silhouette edge found the edges sharing a vertex with it, until the contour is closed.
/// Silhouette loops that none of these touch are missed; nothing else differs from the
/// brute force (same kinds, same order). Previous indices past g's edges are ignored; a g
/// without its edge index gets one made for the call.
DetectedEdges detect_edges(const MeshGeometry& g, const Camera& cam, const DetectOptions& opt = {},
                           const std::vector<uint32_t>& previous_silhouette = {}, uint64_t seed = 0);

/// The image-space length of edges [output px]: the distance between each edge's projected
/// ends, summed; an edge with an end at or behind the eye's plane (clip w <= 0) counts 0.
double image_length_px(const MeshGeometry& g, const Camera& cam, const std::vector<uint32_t>& edges);

}  // namespace inkline
