#include "options/plot_options.h"

namespace inkline {
namespace {

void plotter_style(Style& s) {
  s.mode = StrokeMode::Centerline;
  s.taper = TaperMode::None;
  s.flare = FlareMode::None;
  s.depth_cue = 0.0;
  s.distance_cue = false;
  s.wiggle_width = 0.0;
  s.alpha_fade = 0.0;
  s.texture_file.clear();
  s.texture_alpha.clear();
  s.texture_period_px = 0.0;
  s.color.a = 1.0;
}

void plotter_kinds(KindStyles& k) {
  plotter_style(k.silhouette);
  plotter_style(k.border);
  plotter_style(k.crease);
}

}  // namespace

void plotter_styles(StyleOptions& style, HatchOptions& hatch) {
  plotter_kinds(style.styles);
  for (auto& [mesh, kinds] : style.per_mesh) plotter_kinds(kinds);
  style.clean_outlines = false;  // no outline polygons left to clean
  hatch.fade = HatchFade::Off;
}

}  // namespace inkline
