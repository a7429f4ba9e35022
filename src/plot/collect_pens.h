#pragma once
// Plotter mode, step 1: a frame's strokes as pen-down polylines, grouped by pen.
#include <cstddef>
#include <vector>

#include "core/frame.h"
#include "plot/polyline.h"

namespace inkline::plot {

struct CollectedPens {
  std::vector<PenPaths> pens;  // in the order each pen is first drawn with (drawing order)
  size_t strokes = 0;          // strokes read (those drawn: two points or more)
  size_t fills_outlined = 0;   // Paint::Fill polygons, traced as their closed outline
  size_t dashes = 0;           // pen-down pieces cut from dashed strokes
};

/// Every stroke of every layer, in drawing order, as polylines: cubic Béziers flattened to
/// tol::kPlotFlattenPx, closed strokes closed by repeating their first point, dashed strokes
/// cut into one polyline per dash (SVG's dash array and offset), a Paint::Fill polygon (none
/// are left when the styles were made for the plotter, options/plot_options.h) traced as its
/// closed outline. A stroke of fewer than two points draws nothing and is left out (as
/// export/ does). Opacity is dropped: a pen is the stroke's colour and width.
CollectedPens collect_pens(const Frame& frame);

/// A chain of cubic Béziers p0 c0 c1 p1 … flattened to within tol_px of the curve (each
/// piece halved until its control points lie within tol_px of its chord).
Polyline flatten_cubic(const std::vector<glm::dvec2>& points, double tol_px);

/// The dashes of a polyline under a dash pattern (on, off, … lengths, an odd count repeated
/// twice as SVG does) started offset into it; dashes of zero length are left out.
std::vector<Polyline> cut_dashes(const Polyline& line, const std::vector<double>& dash, double offset);

}  // namespace inkline::plot
