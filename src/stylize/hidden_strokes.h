#pragma once
// Hidden lines drawn (--hidden): dashed centerlines whose dashes start and end on a dash at
// path ends and corners (docs/styles.md, "Hidden lines and line weights").
#include <vector>

#include "core/path.h"
#include "core/stroke.h"
#include "options/style.h"

namespace inkline {

/// The dash array of a polyline of pen dashes `dash` and gaps `gap` [output px], fitted so
/// that every piece between corners (a turn above tol::kHiddenDashCornerDeg; a closed
/// polyline's first point is one too) begins and ends on a dash: a piece of length L gets
/// n >= 1 gaps and n + 1 dashes, n the nearest to (L − dash) / (dash + gap), all of them
/// stretched alike to fill it, when the stretch is within tol::kHiddenDashMaxStretch either
/// way; else the piece is drawn solid. At a corner the dashes of both pieces join into one
/// that turns it. Returns on, off, on, … lengths summing to the polyline's length, closed by
/// one more gap as long as the polyline (so that the array never repeats); empty when the
/// whole polyline is solid, or when dash + gap is below limits::kMinDashPeriodPx. points: a
/// closed polyline without its first point repeated.
std::vector<double> fitted_dashes(const std::vector<glm::dvec2>& points, bool closed, double dash,
                                  double gap);

/// One dashed centerline stroke per path, with the hidden style of its mesh
/// (StyleOptions::hidden_for: width_px and colour; dashes hidden_dash()), dashes fitted
/// (fitted_dashes). styles: widths in px (styles_in_px).
std::vector<Stroke> hidden_strokes(const std::vector<Path>& paths, const StyleOptions& styles);

}  // namespace inkline
