#pragma once
// The crawl of a dashed animation, measured on the SVG files inkline wrote (docs/accuracy.md,
// "Coherence"): where the dashes of each frame are, and how many of them jumped.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::test {

/// The centre of every dash of an SVG drawn with a dashed style: each dash is its own
/// subpath (inkline writes one per dash), its centre the point at half its arc length
/// [px]. Subpaths of hatching groups (an ancestor <g> whose id contains "hatching") are
/// left out.
std::vector<glm::dvec2> dash_centres(const std::string& svg_file);

/// The arc length of every dash [px], in the same order.
std::vector<double> dash_lengths(const std::string& svg_file);

/// The jumped share of frame k+1 against frame k: the share of `next`'s centres farther than
/// `radius_px` from every centre of `before` (0 when next is empty).
double jumped_share(const std::vector<glm::dvec2>& before, const std::vector<glm::dvec2>& next,
                    double radius_px);

}  // namespace inkline::test
