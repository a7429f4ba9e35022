#include "link/chain_segments.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/math.h"
#include "link/assemble_paths.h"

namespace inkline {
namespace {

// Where an end meets others: a mesh vertex, or else its exact point.
struct Joint {
  uint32_t mesh = 0;
  uint8_t kind = 0;  // the segment's kind, or 0 when kinds join
  bool at_vertex = false;
  uint32_t vertex = 0;
  double x = 0.0, y = 0.0;
  auto key() const { return std::make_tuple(mesh, kind, at_vertex, vertex, x, y); }
};

struct End {
  Joint joint;
  int32_t seg = 0;
  uint8_t end = 0;
};

}  // namespace

std::vector<Path> chain_segments(const std::vector<Segment>& segs, const MeshGeometry& g,
                                 double max_angle_deg, bool join_kinds) {
  std::vector<End> ends;
  ends.reserve(2 * segs.size());
  for (size_t i = 0; i < segs.size(); ++i) {
    const Segment& s = segs[i];
    const bool known = s.edge < g.edges.size();
    for (uint8_t e = 0; e < 2; ++e) {
      End end;
      end.seg = int32_t(i);
      end.end = e;
      end.joint.mesh = s.edge < g.edge_mesh.size() ? g.edge_mesh[s.edge] : 0;
      end.joint.kind = join_kinds ? 0 : uint8_t(s.kind);
      const double t = e == 0 ? s.ta : s.tb;
      if (known && t == double(e)) {
        end.joint.at_vertex = true;
        end.joint.vertex = e == 0 ? g.edges[s.edge].v0 : g.edges[s.edge].v1;
      } else {
        const glm::dvec2 p = e == 0 ? s.a : s.b;
        end.joint.x = p.x, end.joint.y = p.y;
      }
      ends.push_back(end);
    }
  }
  std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) {
    return std::make_tuple(a.joint.key(), a.seg, a.end) < std::make_tuple(b.joint.key(), b.seg, b.end);
  });

  std::vector<SegmentEnd> links(2 * segs.size());
  auto join = [&](const End& a, const End& b) {
    links[2 * size_t(a.seg) + a.end] = {b.seg, b.end};
    links[2 * size_t(b.seg) + b.end] = {a.seg, a.end};
  };
  auto free = [&](const End& a) { return links[2 * size_t(a.seg) + a.end].seg < 0; };
  struct Pair {
    double theta;
    size_t i, j;  // indices into ends
  };
  std::vector<Pair> pairs;
  for (size_t lo = 0; lo < ends.size();) {
    size_t hi = lo + 1;
    while (hi < ends.size() && ends[hi].joint.key() == ends[lo].joint.key()) ++hi;
    if (hi - lo == 2) {  // the curve goes on, through a corner if it turns
      if (ends[lo].seg != ends[lo + 1].seg) join(ends[lo], ends[lo + 1]);
      lo = hi;
      continue;
    }
    pairs.clear();
    for (size_t i = lo; i < hi; ++i)
      for (size_t j = i + 1; j < hi; ++j) {
        if (ends[i].seg == ends[j].seg) continue;
        const Segment& S = segs[size_t(ends[i].seg)];
        const Segment& N = segs[size_t(ends[j].seg)];
        const glm::dvec2 out = ends[i].end == 1 ? S.b - S.a : S.a - S.b;  // leaving S
        const glm::dvec2 in = ends[j].end == 0 ? N.b - N.a : N.a - N.b;   // entering N
        const double theta = angle_between_deg(out, in);
        if (theta < max_angle_deg) pairs.push_back({theta, i, j});
      }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
      return std::tie(a.theta, a.i, a.j) < std::tie(b.theta, b.i, b.j);
    });
    for (const Pair& p : pairs)
      if (free(ends[p.i]) && free(ends[p.j])) join(ends[p.i], ends[p.j]);
    lo = hi;
  }
  return assemble_paths(segs, links, g.edge_mesh);
}

}  // namespace inkline
