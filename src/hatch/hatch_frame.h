#pragma once
// Hatching of one frame (pen-and-ink paper §3): tone, direction and silhouette images, then
// tone-matched placement and the final Bézier strokes. The HatchRenderer holds the mesh
// uploaded for the tone and direction passes, so that frames of one scene share it.
#include <memory>
#include <vector>

#include "core/camera.h"
#include "core/frame.h"
#include "core/mesh_geometry.h"
#include "hatch/hatch_options.h"
#include "hatch/place_strokes.h"
#include "pipeline/stats.h"
#include "raster/direction_image.h"
#include "raster/tone_image.h"

namespace inkline {

struct HatchRenderer {
  ToneRenderer tone;
  DirectionRenderer direction;
  HatchRenderer(const MeshGeometry& g, const ToneOptions& opt)
      : tone(g, opt), direction(g, opt.smooth_angle_deg) {}
};

struct HatchFrame {
  Layer layer;                       // "hatching": cubic Béziers, drawn under the lines
  std::vector<HatchStroke> strokes;  // the strokes list (for the next frame's FrameState)
  /// The layer's strokes rasterized as drawn and the tone image, both blurred by the fixed
  /// Gaussian of kToneErrorBlurSigmaPx: mean absolute difference over object pixels [0–255]
  /// (compare_tone, hatch/tone_error.h).
  double tone_error = 0.0;
};

/// Hatches the frame of g seen by cam. `lines` are the strokes the frame draws as its
/// silhouettes and creases (the strokes stop where they meet them). Adds ms.tone_image,
/// ms.direction_image, ms.silhouette_image, ms.hatch_place, ms.hatch_final and ms.hatch_tone_error to st.
HatchFrame hatch_frame(const MeshGeometry& g, HatchRenderer& r, const Camera& cam,
                       const std::vector<Stroke>& lines, const HatchOptions& opt, FrameStats& st,
                       const std::vector<HatchStroke>* previous = nullptr);

}  // namespace inkline
