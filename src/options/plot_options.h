#pragma once
// Plotter mode (--plotter): the frame re-laid for a pen plotter (src/plot/, docs/pipeline.md,
// "Plotter mode"). Plain data; defaults in the struct.
#include "options/hatch_options.h"
#include "options/style.h"

namespace inkline {

struct PlotOptions {
  /// Whether the frame is re-laid for a plotter: centerlines only, no fills, no opacity,
  /// collinear overlaps drawn once, paths joined and ordered, one layer per pen.
  bool enabled = false;
  /// Path ends at most this far apart on paper are joined into one pen-down path (the gap
  /// drawn straight). vpype's linemerge default [mm]; converted with Frame::mm_per_px.
  double join_mm = 0.05;
  /// Improvement of the greedy order (2-opt with run reversal, Or-opt moves of runs of 1–3 paths,
  /// over neighbour lists): each path is looked at at most about this many times (the
  /// search looks at most improve_passes × paths times; it ends sooner once no move gains).
  int improve_passes = 50;
  /// Nearest path ends looked at per end by the improvement moves [1].
  int neighbours = 10;
};

/// The styles and hatching as a plotter draws them: every style a constant-width centerline
/// (an outline-mode style falls back to its centerline; widths neither tapered nor cued,
/// since a pen has one width), opaque (no alpha fade, no texture, alpha 1); hatching never
/// faded in width or opacity. Geometry (wiggle, dashes) is kept.
void plotter_styles(StyleOptions& style, HatchOptions& hatch);

}  // namespace inkline
