#include "link/link_naive.h"

#include <algorithm>
#include <tuple>

#include "link/assemble_paths.h"

namespace inkline {

std::vector<Path> link_naive(const std::vector<Segment>& segs, const MeshGeometry& g,
                             double max_gap_px, bool join_kinds) {
  // For each edge, its segments in edge order; the first one's a end faces v0, the last
  // one's b end faces v1. Ends facing a vertex: (vertex, segment, end).
  std::vector<std::pair<uint32_t, int32_t>> by_edge;  // (edge, segment)
  for (size_t i = 0; i < segs.size(); ++i) by_edge.emplace_back(segs[i].edge, int32_t(i));
  std::sort(by_edge.begin(), by_edge.end(), [&](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first : segs[size_t(x.second)].ta < segs[size_t(y.second)].ta;
  });
  std::vector<SegmentEnd> links(2 * segs.size());
  auto link = [&](int32_t s, uint8_t e, int32_t n, uint8_t f) {
    const glm::dvec2 p = e ? segs[size_t(s)].b : segs[size_t(s)].a;
    const glm::dvec2 q = f ? segs[size_t(n)].b : segs[size_t(n)].a;
    if (glm::length(p - q) > max_gap_px) return;  // a hidden stretch lies between them
    links[2 * size_t(s) + e] = {n, f};
    links[2 * size_t(n) + f] = {s, e};
  };
  // (vertex, kind or 0 when kinds join, segment, end)
  std::vector<std::tuple<uint32_t, uint8_t, int32_t, uint8_t>> at_vertex;
  for (size_t i = 0; i < by_edge.size();) {
    size_t j = i;
    while (j < by_edge.size() && by_edge[j].first == by_edge[i].first) ++j;
    const MeshEdge& e = g.edges[by_edge[i].first];
    const uint8_t kind = join_kinds ? 0 : uint8_t(segs[size_t(by_edge[i].second)].kind);
    at_vertex.emplace_back(e.v0, kind, by_edge[i].second, 0);
    at_vertex.emplace_back(e.v1, kind, by_edge[j - 1].second, 1);
    for (size_t k = i + 1; k < j; ++k) link(by_edge[k - 1].second, 1, by_edge[k].second, 0);
    i = j;
  }
  std::sort(at_vertex.begin(), at_vertex.end());

  // Pair the ends facing each vertex, in order, whatever the angle between them.
  for (size_t i = 0; i < at_vertex.size();) {
    size_t j = i;
    auto same = [&](size_t a, size_t b) {
      return std::get<0>(at_vertex[a]) == std::get<0>(at_vertex[b]) && std::get<1>(at_vertex[a]) == std::get<1>(at_vertex[b]);
    };
    while (j < at_vertex.size() && same(i, j)) ++j;
    for (size_t k = i; k + 1 < j; k += 2) {
      const auto [v0, k0, s, e] = at_vertex[k];
      const auto [v1, k1, n, f] = at_vertex[k + 1];
      if (s != n) link(s, e, n, f);
    }
    i = j;
  }
  return assemble_paths(segs, links, g.edge_mesh);
}

}  // namespace inkline
