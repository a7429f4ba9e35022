#pragma once
// A visible portion of a feature edge, in image space (hybrid paper §5: "segment").
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/edge_kind.h"
#include "core/math.h"

namespace inkline {

struct Segment {
  glm::dvec2 a{0.0}, b{0.0};  // endpoints [output px], in the edge's direction v0 -> v1
  double za = 0.0, zb = 0.0;  // NDC depth at a and b
  double ta = 0.0, tb = 1.0;  // edge parameters of a and b (0 at v0, 1 at v1)
  uint32_t edge = 0;          // index into MeshGeometry::edges
  EdgeKind kind = EdgeKind::None;
  /// Other feature edges met on the perpendicular probes of this segment (indices into
  /// MeshGeometry::edges, sorted, unique): candidates for linking.
  std::vector<uint32_t> neighbours;
};

/// Moves end `which` (0 = a, 1 = b) of s to p, a point on or near its line; depth and edge
/// parameter are taken at p's projection onto the segment as it was (clamped to it).
inline void move_segment_end(Segment& s, int which, glm::dvec2 p) {
  const double u = nearest_on_segment(p, s.a, s.b);
  const double z = s.za + (s.zb - s.za) * u, t = s.ta + (s.tb - s.ta) * u;
  if (which == 0) s.a = p, s.za = z, s.ta = t;
  else s.b = p, s.zb = z, s.tb = t;
}

}  // namespace inkline
