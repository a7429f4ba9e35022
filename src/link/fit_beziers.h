#pragma once
// Cubic Bézier fitting of a linked polyline (Schneider, "An algorithm for automatically
// fitting digitized curves", Graphics Gems 1990), with a two-way error bound.
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

struct FitOptions {
  double max_error_px = 1.0;  // [output px] the curve never leaves the polyline by more
  /// Vertices where the polyline turns by more than this stay sharp corners (the curve is
  /// split there, with one-sided tangents).
  double corner_deg = 60.0;  // [degrees]
};

/// Fits a chain of cubic Béziers p0 c0 c1 p1 c2 c3 p2 … (3k + 1 points; for a closed
/// polyline the last point repeats the first) to the polyline, splitting until both hold:
/// every polyline vertex lies within max_error_px of the curve (at its fitted parameter),
/// and samples of the curve every quarter pixel of chord (at least 16 per piece) lie within
/// max_error_px of the polyline. A piece over two points only is the straight segment
/// itself. Consecutive duplicate points are ignored; fewer than 2 distinct points give
/// the points unchanged (0 or 1 of them).
std::vector<glm::dvec2> fit_beziers(const std::vector<glm::dvec2>& polyline, bool closed,
                                    const FitOptions& opt = {});

}  // namespace inkline
