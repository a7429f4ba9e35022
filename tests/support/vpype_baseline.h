#pragma once
// What plotter users run on an SVG today, as the plotter-mode tests' baseline: vpype's
// `linemerge` (join lines whose ends meet within a tolerance, reversing where needed) then
// `linesort` (greedy: the next line is the one with an end nearest the pen, reversed when
// that end is its last point), per layer. Written from vpype 1.14's vpype_cli/operations.py;
// the one difference: linesort starts from the pen's home (0, 0) instead of keeping the
// layer's first line first, so that it counts pen-up travel as inkline does (from home,
// no way back). Brute force on purpose (a reference, not a tool): O(n²) per layer.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::test {

using Line = std::vector<glm::dvec2>;

/// vpype's default linemerge tolerance, 0.05 mm, in px at 96 px per inch.
inline constexpr double kVpypeMergeTolPx = 0.05 / 25.4 * 96.0;

/// vpype linemerge: take the first line left, extend it at its end by the nearest line with
/// an end within tol (reversed when that is its last point), or else at its start (the line
/// turned round first), until none is near; then the next line left.
std::vector<Line> vpype_linemerge(std::vector<Line> lines, double tol_px);

/// vpype linesort (without 2-opt), from home.
std::vector<Line> vpype_linesort(std::vector<Line> lines, glm::dvec2 home = glm::dvec2(0.0));

/// Pen-up travel: home to the first line, each line's end to the next's start, no way back.
double pen_up_travel(const std::vector<Line>& lines, glm::dvec2 home = glm::dvec2(0.0));

/// An SVG's polylines grouped by pen (stroke colour and width, in the order first seen), in
/// document order: how vpype reads by attribute (`read -a stroke -a stroke-width`).
std::vector<std::vector<Line>> svg_pen_layers(const std::string& svg_file);

/// Pairs of segments, anywhere in the layers, that lie on one line and share a piece of
/// positive length (exact, CGAL); each pair once. A sweep in x, so fine on 10⁵ segments.
size_t collinear_overlaps(const std::vector<std::vector<Line>>& layers);

}  // namespace inkline::test
