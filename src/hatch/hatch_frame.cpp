#include "hatch/hatch_frame.h"

#include "hatch/final_strokes.h"
#include "hatch/tone_error.h"
#include "raster/silhouette_image.h"

namespace inkline {

HatchFrame hatch_frame(const MeshGeometry& /*g*/, HatchRenderer& r, const Camera& cam,
                       const std::vector<Stroke>& lines, const HatchOptions& opt, FrameStats& st,
                       const std::vector<HatchStroke>* previous) {
  Timer t;
  const ToneImage tone = r.tone.render(cam, opt.light_dir);
  st.add_ms("tone_image", t.ms());
  t.restart();
  const DirectionImage direction = r.direction.render(cam);
  st.add_ms("direction_image", t.ms());
  t.restart();
  const SilhouetteImage sil = silhouette_image(lines, cam.width, cam.height);
  st.add_ms("silhouette_image", t.ms());
  t.restart();
  HatchPlacement placed = place_strokes(tone, direction, sil, opt, previous);
  st.add_ms("hatch_place", t.ms());
  t.restart();
  HatchFrame out;
  out.layer = final_strokes(placed.strokes, sil, tone, opt);
  st.add_ms("hatch_final", t.ms());
  t.restart();
  out.tone_error = compare_tone(out.layer.strokes, tone).error;
  st.add_ms("hatch_tone_error", t.ms());
  out.strokes = std::move(placed.strokes);
  return out;
}

}  // namespace inkline
