#pragma once
// Hatching of one frame (pen-and-ink paper §3): tone, direction and silhouette images, then
// tone-matched placement and the final Bézier strokes.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/frame.h"
#include "core/mesh_geometry.h"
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
  /// [0–255] (compare_tone, hatch/tone_error.h). None unless opt.measure_tone_error.
  std::optional<double> tone_error;
  CarryCounts carry;                 // what became of the previous frame's strokes (coherent frames)
  size_t new_strokes = 0;            // strokes placed anew
  /// How far the surface moved the centre of each of the previous frame's strokes that stayed
  /// on it (move_strokes), before placement kept or dropped them [output px].
  std::vector<double> moved_px;
  /// ms of tone_image, direction_image, silhouette_image, (hatch_carry,) hatch_place,
  /// hatch_final and (hatch_tone_error), in that order.
  StageTimes ms;
};

/// What hatching draws with the scene's renderers: the tone and the direction image of the
/// frame. It depends on the camera, the light and the geometry the renderers hold, never on
/// the frame before, so that a sequence may draw it ahead (pipeline/sequence.h).
struct HatchImages {
  ToneImage tone;
  DirectionImage direction;
  StageTimes ms;  // tone_image, direction_image
};

/// The tone and direction images of the frame seen by cam, lit from light_dir (world,
/// towards the light), drawn by renderers (made with shading). with_faces: the direction
/// image keeps the face seen at each pixel (what a carried strokes list is anchored with).
HatchImages hatch_images(SceneRenderers& renderers, const Camera& cam, glm::dvec3 light_dir, bool with_faces);

/// Hatches the frame of g seen by cam (near/far set) from its images (hatch_images, with faces
/// when previous is given). The rest as below; the images' times lead the frame's ms.
HatchFrame hatch_frame(HatchImages images, const MeshGeometry& g, const Camera& cam,
                       const std::vector<Stroke>& lines, const HatchOptions& opt,
                       const std::vector<HatchStroke>* previous = nullptr);

/// Hatches the frame of g seen by cam (near/far set) with the scene's tone and direction
/// renderers (made with shading), lit from light_dir (world, towards the light). `lines` are
/// the strokes the frame draws as its silhouettes and creases (the strokes stop where they
/// meet them). previous: null for a frame drawn on its own (a still, or coherence off);
/// otherwise the strokes list the frame before handed on (empty for a sequence's first
/// frame), whose strokes are moved with the surface and placed again first (§4), new strokes
/// being born with a lifetime and fading in (a first frame's are drawn in full).
HatchFrame hatch_frame(SceneRenderers& renderers, const MeshGeometry& g, const Camera& cam,
                       glm::dvec3 light_dir, const std::vector<Stroke>& lines,
                       const HatchOptions& opt, const std::vector<HatchStroke>* previous = nullptr);

}  // namespace inkline
