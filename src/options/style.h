#pragma once
// Artistic stroke styles (hybrid paper §6): what a stroke looks like, as a mix of the
// paper's operations (width, taper, flare, wiggle, alpha fade, texture, depth and distance
// cues), chosen per mesh and per line kind, and the presets. Plain data; see docs/styles.md.
// The files a style names (wiggle pattern, texture) are read by scene/style_files.h.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/edge_kind.h"
#include "core/stroke.h"

namespace inkline {

/// How a stroke is drawn.
enum class StrokeMode : uint8_t {
  Outline,     // a filled outline polygon of variable width (Paint::Fill)
  Centerline,  // the centerline drawn with a constant-width pen, round caps/joins (Paint::Stroke)
};

/// §6.2.2 gives two tapers: thinning inside the ends, and a rounded extension beyond them.
enum class TaperMode : uint8_t {
  None,
  Inside,  // widths fall to 0 over taper_length_px inside each end: f = sqrt(1 - (1 - s/L)^2)
  Extend,  // vertices added beyond each end along the end segment, rounded: f = sqrt(1 - (s/L)^2)
};

/// §6.2.1 flare f = sqrt(1 - t^2). Forward: t = vertex index / max index (1 at the first
/// vertex, 0 at the last), as the paper gives it. Symmetric: t from -1 to 1 (0 at both ends).
enum class FlareMode : uint8_t { None, Forward, Symmetric };

/// One style. Defaults are the plain line: a 1.5 px black centerline, no operation.
struct Style {
  std::string name = "plain";
  StrokeMode mode = StrokeMode::Centerline;
  double width_px = 1.5;   // nominal width [output px]: rib length = width / 2
  /// > 0: the width on paper, which wins over width_px and becomes px when the frame is
  /// drawn, with its mm_per_px (styles_in_px) [mm]; 0: width_px holds.
  double width_mm = 0.0;
  Rgba color;              // colour and base opacity
  /// Vertices are at most this far apart once an operation needs resampling (§6.2.1:
  /// "in practice, 2-3 pixels").
  double max_spacing_px = 2.5;  // [output px]
  /// Largest rib scale f = |r| / (r . n) at a corner (§6.1: "we limit ... to a factor of 2").
  double miter_limit = 2.0;  // [1]

  TaperMode taper = TaperMode::None;
  double taper_length_px = 8.0;  // inside: thinning length; extend: extension length [output px]

  FlareMode flare = FlareMode::None;

  /// Wiggle: the centerline is moved along its normal by amplitude * d(s) and the width
  /// scaled by 1 + width_amount * w(s), (d, w) from the pattern (the file's, else the seeded
  /// procedural default), repeating every period along the arc length s.
  double wiggle_amplitude_px = 0.0;  // [output px]; 0 = no wiggle
  double wiggle_period_px = 40.0;    // [output px]
  double wiggle_width = 0.0;         // [1]: width varies by ± this fraction
  std::string wiggle_file;           // pattern file (docs/styles.md); empty = procedural
  std::vector<glm::dvec2> wiggle_pattern;  // (d, w) samples over one period, |d|, |w| <= 1

  /// Dashes (a periodic pattern, Bourdev §4): dash_on × dash_period_px of every
  /// dash_period_px of arc length is drawn, so that the pattern's phase is in the file: a
  /// dash array and offset when the phase runs with the arc length, else each dash its own
  /// stroke (docs/styles.md).
  double dash_period_px = 0.0;  // [output px]; 0 = a solid line
  double dash_on = 0.5;         // [1], share of each period drawn, in (0, 1)

  /// Alpha fade: opacity falls linearly along the stroke from 1 to 1 - alpha_fade.
  double alpha_fade = 0.0;  // [1], 0 .. 1

  /// Texture along the stroke: opacity multiplied by an alpha profile stretched over the
  /// stroke's length, kept vector by cutting the stroke into bands of constant opacity.
  std::string texture_file;           // alpha profile file (docs/styles.md); empty = none
  std::vector<double> texture_alpha;  // samples over the stroke's length, 0 .. 1
  /// 0: the profile is stretched over the whole stroke; > 0: it repeats every this much arc
  /// length, a periodic pattern whose phase silhouette particles carry in a sequence.
  double texture_period_px = 0.0;  // [output px]
  /// Most bands one stroke is cut into (fade and texture), and their shortest length.
  int max_bands = 32;
  double min_band_px = 3.0;  // [output px]

  /// Depth cue S (§6.2.3): width * max(0, 1 + S (z_max + z_min - 2 z) / (z_max - z_min)).
  double depth_cue = 0.0;  // [1], 0 .. 1
  /// Distance cue (§6.2.3): width * sqrt(D_c / D_i), D = screen px per world unit at the
  /// mesh origin (so that a mesh twice as near draws sqrt(2) wider).
  bool distance_cue = false;

  /// Whether any operation needs the stroke resampled to max_spacing_px.
  bool needs_resampling() const;
  /// Whether the style draws a wiggle.
  bool wiggles() const { return wiggle_amplitude_px > 0.0 || wiggle_width > 0.0; }
  /// The period of its periodic pattern, whose phase silhouette particles carry from frame
  /// to frame [output px]: the dashes', else the wiggle's, else a repeating texture's; 0 when
  /// it has none. (A style with several keeps the first's phase; the others follow it only
  /// when their periods match.)
  double pattern_period_px() const;
  /// Half the arc length around each of the pattern's centres (phase k × period) that is drawn
  /// at the pattern's own pace when the centres are carried (PhaseCarry::Centres): half a
  /// dash's on-part; a quarter period for wiggles and textures [output px].
  double pattern_centre_half_px() const;
  /// Whether the opacity varies along the stroke (fade or texture: the stroke is cut into bands).
  bool has_bands() const { return alpha_fade > 0.0 || !texture_alpha.empty(); }
};

/// The styles of one mesh, by line kind. A path whose kind has several bits takes the
/// first of silhouette, border, crease that it has. `hidden` draws the occluded parts of
/// every kind (--hidden): its width and colour, always as dashed centerlines
/// (docs/styles.md, "Hidden lines and line weights").
struct KindStyles {
  Style silhouette, border, crease;
  Style hidden = hidden_line(Style{});
  const Style& for_kind(EdgeKind k) const;
  /// The same style for every kind; the hidden lines its thin line (hidden_line).
  static KindStyles all(const Style& s) { return {s, s, s, hidden_line(s)}; }
  /// The hidden line drawn with a visible style s: a centerline of half its width (ISO
  /// 128-20's narrow line of a line group is half its wide line), in its colour, dashed with
  /// ISO 128-20's dashes of 12 widths and gaps of 3.
  static Style hidden_line(const Style& s);
};

/// Which styles the stylize stage uses (FrameOptions::style).
struct StyleOptions {
  /// false: the lines layer is the plain 1.5 px centerline of each path (the output before
  /// styles existed); true: each path is drawn with its style below.
  bool enabled = false;
  KindStyles styles = KindStyles::all(Style{});  // every mesh without its own entry
  std::map<uint32_t, KindStyles> per_mesh;       // by scene mesh index (Path::mesh)
  /// Make each outline polygon simple with CGAL 2D Boolean operations (--clean-outlines).
  bool clean_outlines = false;

  const Style& style_for(uint32_t mesh, EdgeKind kind) const;
  /// The style of a mesh's hidden lines.
  const Style& hidden_for(uint32_t mesh) const;
  /// Whether any style in use has a periodic pattern (pattern_period_px() > 0).
  bool any_periodic() const;
};

/// The options with every width given in mm (Style::width_mm > 0) as px at mm_per_px
/// [mm / output px]: what the stylize stage draws with. Widths in px are left as they are.
StyleOptions styles_in_px(const StyleOptions& opt, double mm_per_px);

/// The dash and gap of a hidden line drawn with style s and pen width width_px [output px]:
/// the style's dash-period and dash-on when it has them, else ISO 128-20's line type 02
/// (dashes 12 d, gaps 3 d, d the pen width).
struct HiddenDash {
  double dash_px = 0.0, gap_px = 0.0;  // [output px]
};
HiddenDash hidden_dash(const Style& s, double width_px);

/// The names --style and <style preset> take, from the one list of presets: "ink", "brush",
/// "sketchy", "technical", "dashed", "sine".
const std::vector<std::string>& style_preset_names();
/// The same names joined for messages: "ink, brush, sketchy, technical".
std::string style_preset_list();

/// The preset of that name (per kind: creases are drawn thinner than silhouettes), or
/// throws InputError naming the known presets.
KindStyles style_preset(const std::string& name);

}  // namespace inkline
