#include "hatch/hatch_frame.h"

#include "core/timer.h"
#include "hatch/carry_strokes.h"
#include "hatch/final_strokes.h"
#include "hatch/tone_error.h"
#include "raster/silhouette_image.h"

namespace inkline {

HatchImages hatch_images(SceneRenderers& renderers, const Camera& cam, glm::dvec3 light_dir, bool with_faces) {
  HatchImages out;
  Timer t;
  out.tone = renderers.tone().render(cam, light_dir);
  out.ms.emplace_back("tone_image", t.ms());
  t.restart();
  out.direction = renderers.direction().render(cam, with_faces);
  out.ms.emplace_back("direction_image", t.ms());
  return out;
}

HatchFrame hatch_frame(HatchImages images, const MeshGeometry& g, const Camera& cam,
                       const std::vector<Stroke>& lines, const HatchOptions& opt,
                       const std::vector<HatchStroke>* previous) {
  HatchFrame out;
  const bool coherent = previous != nullptr;
  const ToneImage& tone = images.tone;
  const DirectionImage& direction = images.direction;
  out.ms = std::move(images.ms);
  Timer t;
  const SilhouetteImage sil = silhouette_image(lines, cam.width, cam.height);
  out.ms.emplace_back("silhouette_image", t.ms());
  MovedStrokes moved;
  if (coherent) {  // §4 i: the list moved with the surface
    t.restart();
    moved = move_strokes(*previous, g, cam, direction);
    out.ms.emplace_back("hatch_carry", t.ms());
  }
  t.restart();
  HatchPlacement placed =
      place_strokes(tone, direction, sil, opt, coherent ? &moved.strokes : nullptr, coherent && previous->empty());
  out.carry = placed.carry;
  out.carry.off_surface += moved.dropped.off_surface;
  out.carry.hidden = moved.dropped.hidden;
  out.carry.lifetime = moved.dropped.lifetime;
  out.new_strokes = placed.strokes.size() - placed.carry.kept;
  for (const HatchStroke& s : moved.strokes) out.moved_px.push_back(s.moved_px);
  if (coherent) anchor_strokes(placed.strokes, g, cam, direction);  // the new ones (lifetimes set by placement)
  out.ms.emplace_back("hatch_place", t.ms());
  t.restart();
  out.layer = final_strokes(placed.strokes, sil, tone, opt);
  out.ms.emplace_back("hatch_final", t.ms());
  if (opt.measure_tone_error) {
    t.restart();
    out.tone_error = compare_tone(out.layer.strokes, tone).error;
    out.ms.emplace_back("hatch_tone_error", t.ms());
  }
  out.strokes = std::move(placed.strokes);
  return out;
}

HatchFrame hatch_frame(SceneRenderers& renderers, const MeshGeometry& g, const Camera& cam,
                       glm::dvec3 light_dir, const std::vector<Stroke>& lines,
                       const HatchOptions& opt, const std::vector<HatchStroke>* previous) {
  return hatch_frame(hatch_images(renderers, cam, light_dir, previous != nullptr), g, cam, lines, opt, previous);
}

}  // namespace inkline
