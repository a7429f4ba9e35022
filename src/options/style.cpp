#include "options/style.h"

#include <cmath>

#include "core/errors.h"
#include "core/math.h"
#include "core/units.h"

namespace inkline {

bool Style::needs_resampling() const {
  return taper == TaperMode::Inside || flare != FlareMode::None || wiggle_amplitude_px > 0.0 ||
         wiggle_width > 0.0 || depth_cue > 0.0;
}

double Style::pattern_period_px() const {
  if (dash_period_px > 0.0) return dash_period_px;
  if (wiggles() && wiggle_period_px > 0.0) return wiggle_period_px;
  if (!texture_alpha.empty() && texture_period_px > 0.0) return texture_period_px;
  return 0.0;
}

double Style::pattern_centre_half_px() const {
  if (dash_period_px > 0.0) return 0.5 * dash_on * dash_period_px;
  return 0.25 * pattern_period_px();
}

const Style& KindStyles::for_kind(EdgeKind k) const {
  if (any(k & EdgeKind::Silhouette)) return silhouette;
  if (any(k & EdgeKind::Border)) return border;
  if (any(k & EdgeKind::Crease)) return crease;
  return silhouette;
}

Style KindStyles::hidden_line(const Style& s) {
  Style h;
  h.name = s.name;
  h.mode = StrokeMode::Centerline;
  h.width_px = s.width_px / 2;
  h.width_mm = s.width_mm / 2;
  h.color = s.color;
  return h;
}

const Style& StyleOptions::style_for(uint32_t mesh, EdgeKind kind) const {
  const auto it = per_mesh.find(mesh);
  return (it == per_mesh.end() ? styles : it->second).for_kind(kind);
}

const Style& StyleOptions::hidden_for(uint32_t mesh) const {
  const auto it = per_mesh.find(mesh);
  return (it == per_mesh.end() ? styles : it->second).hidden;
}

StyleOptions styles_in_px(const StyleOptions& opt, double mm_per_px) {
  StyleOptions out = opt;
  auto convert = [mm_per_px](KindStyles& k) {
    for (Style* s : {&k.silhouette, &k.border, &k.crease, &k.hidden})
      if (s->width_mm > 0.0 && mm_per_px > 0.0) s->width_px = s->width_mm / mm_per_px, s->width_mm = 0.0;
  };
  convert(out.styles);
  for (auto& [mesh, k] : out.per_mesh) convert(k);
  return out;
}

HiddenDash hidden_dash(const Style& s, double width_px) {
  if (s.dash_period_px > 0.0) return {s.dash_on * s.dash_period_px, (1.0 - s.dash_on) * s.dash_period_px};
  return {12.0 * width_px, 3.0 * width_px};  // ISO 128-20, line type 02 (dashed)
}

bool StyleOptions::any_periodic() const {
  auto periodic = [](const KindStyles& k) {
    return k.silhouette.pattern_period_px() > 0.0 || k.border.pattern_period_px() > 0.0 ||
           k.crease.pattern_period_px() > 0.0;
  };
  if (!enabled) return false;
  if (periodic(styles)) return true;
  for (const auto& [mesh, k] : per_mesh)
    if (periodic(k)) return true;
  return false;
}

namespace {

// A dry-brush alpha profile for the brush preset: dense at the start, breaking up towards
// the end.
const std::vector<double> kDryBrushProfile = {1.0,  1.0,  0.95, 0.9, 1.0,  0.85, 0.9, 0.75,
                                              0.85, 0.7,  0.8,  0.6, 0.75, 0.55, 0.6, 0.45};

KindStyles ink() {
  // Pen and ink: filled outlines, rounded extension hiding the seams between strokes,
  // heavier lines in front and on nearer objects.
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 2.2;
  s.taper = TaperMode::Extend;
  s.taper_length_px = 1.1;  // half the width: a round cap
  s.depth_cue = 0.4;
  s.distance_cue = true;
  KindStyles k = KindStyles::all(s);
  k.crease.width_px = 1.2;
  k.crease.taper_length_px = 0.6;
  return k;
}

KindStyles brush() {
  // Brush: wide, flared, thinning ends, a little width wiggle, faded and textured.
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 4.5;
  s.taper = TaperMode::Inside;
  s.taper_length_px = 10.0;
  s.flare = FlareMode::Symmetric;
  s.wiggle_amplitude_px = 0.4;
  s.wiggle_period_px = 30.0;
  s.wiggle_width = 0.3;
  s.alpha_fade = 0.35;
  s.texture_alpha = kDryBrushProfile;
  s.color = {0.08, 0.06, 0.05, 1.0};
  KindStyles k = KindStyles::all(s);
  k.crease.width_px = 2.5;
  return k;
}

KindStyles sketchy() {
  // Sketch: thin pencil centerlines that wander by up to 1.2 px.
  Style s;
  s.mode = StrokeMode::Centerline;
  s.width_px = 1.0;
  s.wiggle_amplitude_px = 1.2;
  s.wiggle_period_px = 25.0;
  s.color = {0.15, 0.15, 0.15, 0.9};
  KindStyles k = KindStyles::all(s);
  k.crease.width_px = 0.7;
  return k;
}

KindStyles technical() {
  // Technical pen for plotters: constant-width centerlines, widths on paper after ISO 128-20's
  // 0.5 mm line group (docs/styles.md, "Hidden lines and line weights"): outlines wide,
  // borders and creases one step of the ISO width series narrower, hidden lines narrow
  // (half the wide line) and dashed 12 d / 3 d.
  Style s;
  s.mode = StrokeMode::Centerline;
  s.width_mm = 0.5;
  s.width_px = s.width_mm / kDefaultMmPerPx;
  KindStyles k = KindStyles::all(s);
  for (Style* thin : {&k.border, &k.crease}) {
    thin->width_mm = 0.35;
    thin->width_px = thin->width_mm / kDefaultMmPerPx;
  }
  return k;
}

KindStyles dashed() {
  // Dashes for a coherent animation (Bourdev): centerline dashes of period 16 px, half on.
  Style s;
  s.mode = StrokeMode::Centerline;
  s.width_px = 1.5;
  s.dash_period_px = 16.0;
  s.dash_on = 0.5;
  return KindStyles::all(s);
}

KindStyles sine() {
  // The paper's sine-wave stroke (Bourdev Fig. 8): the centerline displaced by
  // amplitude × sin(2π phase / period) along its normal.
  Style s;
  s.mode = StrokeMode::Centerline;
  s.width_px = 1.2;
  s.wiggle_amplitude_px = 3.0;
  s.wiggle_period_px = 24.0;
  constexpr int kSamples = 64;
  for (int i = 0; i < kSamples; ++i)
    s.wiggle_pattern.push_back({std::sin(2.0 * kPi * i / kSamples), 0.0});
  return KindStyles::all(s);
}

/// The presets, in the order --help and the docs list them: the one list of their names.
struct Preset {
  const char* name;
  KindStyles (*make)();
};
constexpr Preset kPresets[] = {{"ink", ink}, {"brush", brush}, {"sketchy", sketchy}, {"technical", technical},
                             {"dashed", dashed}, {"sine", sine}};

}  // namespace

const std::vector<std::string>& style_preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Preset& p : kPresets) v.push_back(p.name);
    return v;
  }();
  return names;
}

std::string style_preset_list() {
  std::string list;
  for (const auto& n : style_preset_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

KindStyles style_preset(const std::string& name) {
  for (const Preset& p : kPresets) {
    if (name != p.name) continue;
    KindStyles k = p.make();
    for (Style* s : {&k.silhouette, &k.border, &k.crease, &k.hidden}) s->name = name;
    return k;
  }
  throw InputError("unknown style preset '" + name + "' (known: " + style_preset_list() + ")");
}

}  // namespace inkline
