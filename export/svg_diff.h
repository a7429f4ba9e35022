#pragma once
// The vector diff users put in their regression tests (`inkline diff A.svg B.svg`): how much
// of one drawing lies within a tolerance of the other. Reads SVG with pugixml; sees no
// Cairo, no mesh. Hostile input is refused or bounded: nesting, <use> expansion and vertices
// are limited (core/limits.h), and a comparison's cost grows with neither --tol nor the length
// of a segment. The reader is export/svg_diff_read.cpp, the segment index
// export/svg_diff_index.{h,cpp}, the measures and reports export/svg_diff.cpp.
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

/// A drawing as polylines in the root's user units (output px for inkline's files).
struct SvgGeometry {
  std::vector<std::vector<glm::dvec2>> polylines;  // one per subpath, curves flattened
  size_t paths = 0;   // drawing elements read (path, polyline, polygon, line, rect, via use)
  size_t points = 0;  // polyline vertices after flattening
};

struct SvgReadOptions {
  /// Curves (C/S/Q/T) are flattened, after their element's transforms, until every chord is
  /// within this of its piece of curve (and so the curve within this of its chords). Raised
  /// for curves too wide or too far out to reach it (tol::kDiffFlattenRel, tol::kDiffSameRel).
  double flatten_tol_px = 0.01;  // [px]
  /// Non-empty: only the drawing elements inside a <g> whose id contains this (an inkline
  /// layer: "hidden", "lines", "hatching"; also an Inkscape layer whose id holds the name)
  /// are read; a file with no such group is refused.
  std::string layer;
};

/// Reads every drawing element of an SVG file: <path> (M L H V C S Q T Z, absolute and
/// relative), <polyline>, <polygon>, <line>, <rect>, and <use> of <symbol>/<g>/element
/// definitions, under nested transforms (translate, scale, rotate, matrix, skewX, skewY).
/// Content of <defs>, <symbol>, <clipPath>, <mask>, <pattern>, <marker> counts only through
/// <use>. Throws InputError, one line naming the file (and line) that quotes at most a short
/// escaped excerpt of the input, when the file cannot be read or parsed as XML, holds a
/// control character (raw or as a reference such as &#0;: not XML, never a silent cut), an
/// elliptical arc (A/a), a non-finite number, or goes beyond a limit of core/limits.h (nesting
/// depth, <use> chain, elements after <use> expansion, vertices).
SvgGeometry read_svg_geometry(const std::string& path, const SvgReadOptions& opt = {});

/// The same from SVG text in memory (source names it in errors).
SvgGeometry parse_svg_geometry(const std::string& text, const std::string& source,
                               const SvgReadOptions& opt = {});

struct DiffOptions {
  /// A point "matches" when within this of the other drawing [px]; 0 asks for the same
  /// geometry. Below the floor, max(tol::kDiffSamePx, tol::kDiffSameRel × the largest
  /// |coordinate|) (the rounding of the coordinates), the floor is used instead.
  double tol_px = 1.0;
  double min_score = 0.999;  // pass when precision and recall are both at least this [1]
};

struct DiffResult {
  double precision = 1.0;  // share of A's length within tol of B (1 when A is empty), exact
  double recall = 1.0;     // share of B's length within tol of A (1 when B is empty), exact
  double f1 = 1.0;         // harmonic mean of precision and recall
  /// Symmetric Hausdorff distance [px] (inf when one side is empty): at most one floor step
  /// (tol::kDiffFloorStepPx, tol::kDiffFloorStepRel) below the true value, never above.
  double hausdorff = 0.0;
  double length_a = 0.0, length_b = 0.0;  // [px]
  size_t paths_a = 0, paths_b = 0, points_a = 0, points_b = 0;
  double tol_used_px = 0.0;  // the match distance used: tol_px, or the floor [px]
  bool tol_clamped = false;  // tol_px > 0 was below the floor and was raised to it
  /// Points at which the distance to the other drawing was measured (for the Hausdorff
  /// distance): at most 2 (length_a + length_b) / floor step + 2 per segment, whatever tol_px.
  size_t samples = 0;
  bool pass = true;  // precision >= min_score && recall >= min_score
};

/// Compares two sets of polylines (paths/points counts are taken as the polylines'). A
/// polyline of one point is a point. Throws InputError on a non-finite coordinate.
DiffResult diff_polylines(const std::vector<std::vector<glm::dvec2>>& a,
                          const std::vector<std::vector<glm::dvec2>>& b, const DiffOptions& opt = {});

/// Compares two drawings (counts from the SVG elements).
DiffResult diff_geometry(const SvgGeometry& a, const SvgGeometry& b, const DiffOptions& opt = {});

/// {"precision": …, "recall": …, "f1": …, "hausdorff_px": …, "tol_px": …, "tol_used_px": …,
/// "tol_clamped": …, "pass": …, …}
std::string diff_json(const DiffResult& r, const DiffOptions& opt);

/// Human-readable lines of the same figures, and a note when the tolerance was raised.
std::string diff_text(const DiffResult& r, const DiffOptions& opt);

}  // namespace inkline
