#pragma once
// The paths of an SVG file inkline wrote, read back as polylines: what the measures on output
// files (dash crawl, carried hatch strokes) look at.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::test {

struct SvgPath {
  std::vector<std::vector<glm::dvec2>> subpaths;  // absolute M, L, C (flattened), Z, as Cairo writes them [px]
  std::string style;                              // the path's style attribute
  bool hatching = false;                          // inside a group whose id contains "hatching"
};

/// Every <path> of the file, in document order. Throws std::runtime_error when the file cannot
/// be read.
std::vector<SvgPath> svg_paths(const std::string& svg_file);

/// The value of one property in an SVG style attribute ("" when absent).
std::string style_value(const std::string& style, const std::string& name);

/// The numbers in a piece of SVG text (a path's data, a dash array), in order.
std::vector<double> svg_numbers(const std::string& text);

}  // namespace inkline::test
