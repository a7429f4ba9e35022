#include "hatch/hatch_frame.h"

#include "core/timer.h"
#include "hatch/final_strokes.h"
#include "hatch/tone_error.h"
#include "raster/silhouette_image.h"

namespace inkline {

HatchFrame hatch_frame(SceneRenderers& renderers, const Camera& cam, glm::dvec3 light_dir,
                       const std::vector<Stroke>& lines, const HatchOptions& opt,
                       const std::vector<HatchStroke>* previous) {
  HatchFrame out;
  Timer t;
  const ToneImage tone = renderers.tone().render(cam, light_dir);
  out.ms.emplace_back("tone_image", t.ms());
  t.restart();
  const DirectionImage direction = renderers.direction().render(cam);
  out.ms.emplace_back("direction_image", t.ms());
  t.restart();
  const SilhouetteImage sil = silhouette_image(lines, cam.width, cam.height);
  out.ms.emplace_back("silhouette_image", t.ms());
  t.restart();
  HatchPlacement placed = place_strokes(tone, direction, sil, opt, previous);
  out.ms.emplace_back("hatch_place", t.ms());
  t.restart();
  out.layer = final_strokes(placed.strokes, sil, tone, opt);
  out.ms.emplace_back("hatch_final", t.ms());
  t.restart();
  out.tone_error = compare_tone(out.layer.strokes, tone).error;
  out.ms.emplace_back("hatch_tone_error", t.ms());
  out.strokes = std::move(placed.strokes);
  return out;
}

}  // namespace inkline
