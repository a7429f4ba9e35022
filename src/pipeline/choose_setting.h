#pragma once
// --accuracy PX: the cheapest visibility setting (ID image at some id-scale, or exact) whose
// drawn paths lie within PX of the exact mode's on the scene at hand, chosen by probing it
// (docs/accuracy.md, "Accuracy on request").
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/mesh_geometry.h"
#include "options/frame_options.h"
#include "raster/scene_renderers.h"

namespace inkline {

/// One candidate setting, as the chooser saw it.
struct SettingProbe {
  double id_scale = 0.0;          // 0: the exact mode
  double cost_estimate_ms = 0.0;  // its modelled frame cost (tol::kCost*)
  bool probed = false;            // drawn and compared on the sample tiles
  double precision = 0.0;         // share of its drawn length in the tiles within PX of exact
  double recall = 0.0;            // share of the exact drawn length in the tiles within PX of it
};

struct SettingChoice {
  VisibilityMode mode = VisibilityMode::Exact;
  double id_scale = 1.0;               // when mode is IdImage
  std::vector<SettingProbe> probes;    // the candidates in the order considered, the exact mode last
  size_t sample_tiles = 0;             // tiles of the image the comparison looked at
  size_t sample_features = 0;          // feature edges seen exactly for it (of features)
  size_t features = 0;
  double sample_length_px = 0.0;       // exact drawn length inside the sample tiles
  std::string reason;                  // one line for the user
};

/// The setting for drawing g from cam with opt's lines and linking, such that its drawn paths
/// are within px of the exact mode's (at least tol::kAccuracySampleShare of the length both ways
/// on the sample), at the least modelled cost:
/// - below tol::kAccuracyExactBelowPx the exact mode, without probing;
/// - otherwise the exact mode's paths are found for the feature edges reaching a fixed lattice of
///   sample tiles (a 1/tol::kAccuracyTileStride share of the image, each tile grown by
///   tol::kAccuracyTileMarginPx: a px beyond that margin is judged conservatively); id-scales
///   0.5, 1, 2, 4 that
///   fit max_image_side are tried cheapest first, each drawn whole and compared inside the tiles,
///   and the first within px is taken; an id-scale whose modelled cost exceeds the exact mode's
///   ends the search, since the exact mode is then cheaper and exact.
/// renderers must have an ID rasterizer unless px is below tol::kAccuracyExactBelowPx.
/// Deterministic: the costs are modelled from counts, never timed. A larger px never gives a
/// setting of higher modelled cost.
SettingChoice choose_setting(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt, double px,
                             SceneRenderers& renderers, int max_image_side);

}  // namespace inkline
