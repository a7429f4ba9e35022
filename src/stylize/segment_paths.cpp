#include "stylize/segment_paths.h"

namespace inkline {

std::vector<Path> segment_paths(const std::vector<Segment>& segments, const MeshGeometry& g) {
  std::vector<Path> out;
  out.reserve(segments.size());
  for (const Segment& s : segments) {
    Path p;
    p.points = {s.a, s.b};
    p.depth = {s.za, s.zb};
    p.kind = s.kind;
    p.mesh = s.edge < g.edge_mesh.size() ? g.edge_mesh[s.edge] : 0;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace inkline
