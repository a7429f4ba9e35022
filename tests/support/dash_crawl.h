#pragma once
// The crawl of a dashed animation, measured on the SVG files inkline wrote (docs/accuracy.md,
// "Coherence"): where the dashes of each frame are, and how many of them jumped.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::test {

/// The centre of every dash of an SVG drawn with a dashed style [px]: a path with a
/// stroke-dasharray holds a dash per "on" interval of its pattern (started
/// stroke-dashoffset into it), counted at the interval's centre when that lies on the path
/// (a dash cut by the path's end counts where its pattern puts it); a path without one is
/// one dash (inkline writes a stretching stroke's dashes so), centred at half its arc
/// length. Paths of hatching groups (an ancestor whose id contains "hatching") are left
/// out. Throws std::runtime_error when the file cannot be read.
std::vector<glm::dvec2> dash_centres(const std::string& svg_file);

/// The length of every dash [px], in the same order: a dash array's "on" length, or the
/// path's arc length.
std::vector<double> dash_lengths(const std::string& svg_file);

/// The arc length between each two successive dash centres of a path with a dash array
/// (both counted, in the sense of dash_centres) [px]: the pattern's period where it is one.
std::vector<double> dash_spacings(const std::string& svg_file);

/// The jumped share of frame k+1 against frame k: the share of `next`'s centres farther than
/// `radius_px` from every centre of `before` (0 when next is empty).
double jumped_share(const std::vector<glm::dvec2>& before, const std::vector<glm::dvec2>& next,
                    double radius_px);

/// Why the jumped dashes of frame k+1 jumped, read from the two files: for each centre of
/// `next_svg` farther than radius_px from every centre of `before_svg`, what frame k drew
/// nearest it (every jumped dash is counted once, in the first class that holds).
struct JumpCauses {
  size_t dashes = 0;          // dash centres of next_svg
  size_t jumped = 0;
  size_t line_moved = 0;      // no line of frame k within radius_px (it moved, or is new), or one
                              // in phase whose move across added to the dash's along it is more
  size_t no_line = 0;         // of line_moved: no line of frame k within radius_px at all (a floor
                              // that no phase can lower)
  size_t end_crossed = 0;     // the nearest line of frame k, nearest at its path's end, held a dash
                              // centre here in its pattern, beyond that end: the end moved past it
  size_t pattern_at_end = 0;  // its pattern put no dash here, and this dash lies within P/4 of
                              // its own path's end
  size_t pattern_inside = 0;  // its pattern put no dash here, elsewhere on the path
};
JumpCauses jump_causes(const std::string& before_svg, const std::string& next_svg, double radius_px);

}  // namespace inkline::test
