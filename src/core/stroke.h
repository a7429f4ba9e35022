#pragma once
// A drawable mark: what export/ draws. Plain data; export/ sees only this and frame.h.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/edge_kind.h"

namespace inkline {

struct Rgba {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;
};

enum class Paint : uint8_t {
  Stroke,  // a centerline drawn with a pen of `width` (round caps and joins)
  Fill,    // a closed outline polygon, filled
};

struct Stroke {
  /// Image-space points [output px]. A polyline when !cubic; when cubic, a chain of cubic
  /// Béziers p0 c0 c1 p1 c2 c3 p2 … (3k + 1 points).
  std::vector<glm::dvec2> points;
  bool cubic = false;
  bool closed = false;
  Paint paint = Paint::Stroke;
  double width = 1.0;  // pen width for Paint::Stroke [output px]
  /// Paint::Stroke: a dash pattern (on, off, on, … lengths [output px]) started dash_offset
  /// into it at the first point, as SVG's stroke-dasharray and stroke-dashoffset and Cairo's
  /// cairo_set_dash say it; empty: a solid line.
  std::vector<double> dash;
  double dash_offset = 0.0;  // [output px]
  Rgba color;
  EdgeKind kind = EdgeKind::None;  // the kinds of line it draws (a feature line's)
  uint32_t mesh = 0;               // the scene mesh it draws (a feature line's)
};

}  // namespace inkline
