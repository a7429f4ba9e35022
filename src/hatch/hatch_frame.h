#pragma once
// Hatching of one frame (pen-and-ink paper §3): tone, direction and silhouette images, then
// tone-matched placement and the final Bézier strokes.
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/frame.h"
#include "core/stage_times.h"
#include "options/hatch_options.h"
#include "hatch/place_strokes.h"
#include "raster/scene_renderers.h"

namespace inkline {

struct HatchFrame {
  Layer layer;                       // "hatching": cubic Béziers, drawn under the lines
  std::vector<HatchStroke> strokes;  // the strokes list (for the next frame's FrameState)
  /// The layer's strokes rasterized as drawn and the tone image, both blurred by the fixed
  /// Gaussian of tol::kToneErrorBlurSigmaPx: mean absolute difference over object pixels
  /// [0–255] (compare_tone, hatch/tone_error.h).
  double tone_error = 0.0;
  /// ms of tone_image, direction_image, silhouette_image, hatch_place, hatch_final and
  /// hatch_tone_error, in that order.
  StageTimes ms;
};

/// Hatches the frame seen by cam with the scene's tone and direction renderers (made with
/// shading), lit from light_dir (world, towards the light). `lines` are the strokes the frame
/// draws as its silhouettes and creases (the strokes stop where they meet them). previous
/// (may be null): the last frame's strokes, their centres moved with the object.
HatchFrame hatch_frame(SceneRenderers& renderers, const Camera& cam, glm::dvec3 light_dir,
                       const std::vector<Stroke>& lines, const HatchOptions& opt,
                       const std::vector<HatchStroke>* previous = nullptr);

}  // namespace inkline
