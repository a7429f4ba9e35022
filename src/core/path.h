#pragma once
// A chain of segments that forms one continuous image-space curve (hybrid paper §5).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/edge_kind.h"

namespace inkline {

struct Path {
  std::vector<glm::dvec2> points;  // [output px]
  std::vector<double> depth;       // NDC depth per point (same size as points)
  bool closed = false;
  EdgeKind kind = EdgeKind::None;  // union of the kinds of its segments
  uint32_t mesh = 0;               // scene mesh index (MeshGeometry::edge_mesh of its edges)
  /// The periodic pattern's phase at each point, unwrapped (increasing along the path)
  /// [output px]; a closed path has one more, at its return to the first point. Set by the
  /// silhouette particles (src/particles/) in a coherent sequence; empty: the stroke seeds
  /// its own phase from its first point.
  std::vector<double> phase;
};

/// A path's points as a polyline, a closed one back to its first point: what is drawn.
inline std::vector<glm::dvec2> path_polyline(const Path& p) {
  std::vector<glm::dvec2> q = p.points;
  if (p.closed && p.points.size() > 2) q.push_back(p.points.front());
  return q;
}

/// Each path's polyline (path_polyline), for the comparisons of inkline diff (diff_polylines)
/// and the accuracy measures.
inline std::vector<std::vector<glm::dvec2>> path_polylines(const std::vector<Path>& paths) {
  std::vector<std::vector<glm::dvec2>> out;
  out.reserve(paths.size());
  for (const Path& p : paths) out.push_back(path_polyline(p));
  return out;
}

}  // namespace inkline
