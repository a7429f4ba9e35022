#pragma once
// The carried share of a hatched animation, measured on the SVG files inkline wrote
// (docs/accuracy.md, "Hatching across frames"): which hatch strokes of a frame were drawn
// again, in the same place, in the frame after.
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::test {

using StrokeEnds = std::pair<glm::dvec2, glm::dvec2>;  // first and last point of a stroke [px]

/// The end points of every hatch stroke of an SVG: each subpath of a path inside a group
/// whose id contains "hatching". Throws std::runtime_error when the file cannot be read.
std::vector<StrokeEnds> hatch_stroke_ends(const std::string& svg_file);

/// The carried share of frame k+1 against frame k: the share of `next`'s strokes for which
/// some stroke of `before` has both end points within radius_px of its end points, in either
/// direction (0 when next is empty).
double carried_share(const std::vector<StrokeEnds>& before, const std::vector<StrokeEnds>& next,
                     double radius_px);

}  // namespace inkline::test
