#pragma once
// The vector diff users put in their regression tests (`inkline diff A.svg B.svg`): how much
// of one drawing lies within a tolerance of the other. Reads SVG with pugixml; sees no
// Cairo, no mesh.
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
  /// Curves (C/S/Q/T) are flattened until the chord is within this of the curve.
  double flatten_tol_px = 0.01;  // [px]
};

/// Reads every drawing element of an SVG file: <path> (M L H V C S Q T Z, absolute and
/// relative), <polyline>, <polygon>, <line>, <rect>, and <use> of <symbol>/<g>/element
/// definitions, under nested transforms (translate, scale, rotate, matrix, skewX, skewY).
/// Elliptical arcs (A/a) are rejected. Content of <defs>, <symbol>, <clipPath>, <mask>,
/// <pattern>, <marker> counts only through <use>. Throws InputError naming the file when it
/// cannot be read or parsed, or holds a non-finite number.
SvgGeometry read_svg_geometry(const std::string& path, const SvgReadOptions& opt = {});

/// The same from SVG text in memory (source names it in errors).
SvgGeometry parse_svg_geometry(const std::string& text, const std::string& source,
                               const SvgReadOptions& opt = {});

struct DiffOptions {
  /// A point "matches" when within this of the other drawing [px]; 0 asks for the same
  /// geometry (within tol::kDiffSamePx, the rounding of the distance computation).
  double tol_px = 1.0;
  double min_score = 0.999;  // pass when precision and recall are both at least this [1]
  /// Polylines are sampled at most this far apart (and at most tol_px / 4 when tol_px > 0) [px].
  double max_sample_step_px = 0.25;
};

struct DiffResult {
  double precision = 1.0;  // share of A's length within tol of B (1 when A is empty)
  double recall = 1.0;     // share of B's length within tol of A (1 when B is empty)
  double f1 = 1.0;         // harmonic mean of precision and recall
  double hausdorff = 0.0;  // symmetric Hausdorff distance [px] (inf when one side is empty)
  double length_a = 0.0, length_b = 0.0;  // [px]
  size_t paths_a = 0, paths_b = 0, points_a = 0, points_b = 0;
  bool pass = true;  // precision >= min_score && recall >= min_score
};

/// Compares two sets of polylines (paths/points counts are taken as the polylines').
DiffResult diff_polylines(const std::vector<std::vector<glm::dvec2>>& a,
                          const std::vector<std::vector<glm::dvec2>>& b, const DiffOptions& opt = {});

/// Compares two drawings (counts from the SVG elements).
DiffResult diff_geometry(const SvgGeometry& a, const SvgGeometry& b, const DiffOptions& opt = {});

/// {"precision": …, "recall": …, "f1": …, "hausdorff_px": …, "tol_px": …, "pass": …, …}
std::string diff_json(const DiffResult& r, const DiffOptions& opt);

/// Human-readable lines of the same figures.
std::string diff_text(const DiffResult& r, const DiffOptions& opt);

}  // namespace inkline
