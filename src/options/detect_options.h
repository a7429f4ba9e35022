#pragma once
// Options of edge classification (src/silhouette/).
#include <cstdint>

#include "core/edge_kind.h"

namespace inkline {

/// How silhouette edges are searched (hybrid paper §2). Borders and creases are found whole
/// either way.
enum class DetectMethod : uint8_t {
  Brute,   // every edge, every frame
  Random,  // Markosian et al.: last frame's silhouettes and a random share of the edges,
           // followed along the contour; a first frame (or a still) tests every edge
};

struct DetectOptions {
  EdgeKind kinds = EdgeKind::All;  // kinds returned as features (all kinds are counted)
  double crease_angle_deg = 60.0;  // normals differing by more than this make a crease [degrees]
  DetectMethod method = DetectMethod::Brute;
  /// Random: the share of all edges tested at random each frame, besides last frame's
  /// silhouettes and the edges the contour walk reaches [1, in [0, 1]].
  double random_fraction = 0.25;
  /// Also draw the occluded parts of the feature lines, dashed, in a layer of their own
  /// (--hidden): detect_edges then also returns the sharp edges between two back faces
  /// (DetectedEdges::sharp), whose occluded parts are hidden lines too.
  bool hidden = false;
};

}  // namespace inkline
