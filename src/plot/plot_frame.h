#pragma once
// Plotter mode (--plotter): a finished frame re-laid for a pen plotter (docs/pipeline.md,
// "Plotter mode"). Entry of the src/plot/ stage.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/frame.h"
#include "core/stage_times.h"
#include "options/plot_options.h"

namespace inkline {

/// The figures of a plotted frame (--stats counts.plot.*). Lengths on paper, with the
/// frame's mm_per_px. Pen-up travel starts at the origin (0, 0), the drawing's top-left
/// corner, for every pen, and the way back home is not counted.
struct PlotCounts {
  double pen_down_mm = 0.0;       // length drawn (join bridges included)
  double pen_up_mm = 0.0;         // pen-up travel in the order drawn
  double pen_up_mm_before = 0.0;  // ... of the joined paths in the frame's own order
  double pen_up_mm_greedy = 0.0;  // ... after the greedy order, before 2-opt and Or-opt
  size_t strokes = 0;             // strokes of the frame read
  size_t paths_before = 0;        // polylines before joining (after dashes cut, overlaps taken out)
  size_t paths = 0;               // pen-down paths drawn
  size_t pens = 0;                // layers, one per pen
  size_t overlap_pieces = 0;      // segments that lost a collinear overlap
  double overlap_mm = 0.0;        // the length taken out
  size_t joins = 0;               // pairs of path ends joined
  size_t fills_outlined = 0;      // fill polygons drawn as their outline (none when styles are made for the plotter)
  size_t dashes = 0;              // pen-down pieces cut from dashed strokes
  int passes = 0;                 // improvement passes run, over every pen
};

/// The counts by name, in this order: pen_down_mm, pen_up_mm, paths (the three), then
/// pen_up_mm_before, pen_up_mm_greedy, paths_before, strokes, pens, joins, overlap_pieces,
/// overlap_mm, dashes, fills_outlined, passes (--stats puts them under counts.plot).
std::vector<std::pair<std::string, double>> plot_count_list(const PlotCounts& c);

struct PlotFrame {
  Frame frame;  // one Lines or Hatching layer per pen, named "pen-1", "pen-2", …
  PlotCounts counts;
  StageTimes ms;  // plot_collect, plot_overlaps, plot_join, plot_order
};

/// The frame as a plotter draws it: every stroke a pen-down polyline (plot/collect_pens.h),
/// opaque; per pen (a colour and width; pens in the order first drawn with, so hatching's
/// before the lines'), collinear overlapping pieces drawn once (plot/remove_overlaps.h),
/// paths joined end to end within opt.join_mm (plot/join_paths.h), and ordered to shorten
/// pen-up travel (plot/order_paths.h), each pen's layer from the origin. Strokes come out as
/// plain polylines of width and colour of their pen, alpha 1, no dashes, never closed
/// (a closed path repeats its first point). Deterministic.
PlotFrame plot_frame(const Frame& frame, const PlotOptions& opt);

}  // namespace inkline
