#include "scene/pair_edges.h"

#include <algorithm>
#include <cstdint>

namespace inkline {
namespace {

/// No corner: a half-edge the soup does not have.
constexpr uint32_t kNoCorner = 0xffffffffu;

/// A half-edge leaving a vertex: where it goes and the corner (3 × face + i) it leaves from.
struct Outgoing {
  uint32_t to, corner;
};

/// The half-edges leaving each vertex, as compressed rows sorted by where they go.
struct HalfEdges {
  std::vector<uint32_t> offsets;  // n_vertices + 1
  std::vector<Outgoing> out;      // 3 per triangle

  /// The corner of the half-edge a -> b, or kNoCorner.
  uint32_t find(uint32_t a, uint32_t b) const {
    const Outgoing* first = out.data() + offsets[a];
    const Outgoing* last = out.data() + offsets[a + 1];
    const Outgoing* it =
        std::lower_bound(first, last, b, [](const Outgoing& o, uint32_t v) { return o.to < v; });
    return it != last && it->to == b ? it->corner : kNoCorner;
  }
};

uint32_t corner_vertex(const std::vector<glm::uvec3>& t, uint32_t c) { return t[c / 3][c % 3]; }
uint32_t next_vertex(const std::vector<glm::uvec3>& t, uint32_t c) { return t[c / 3][(c % 3 + 1) % 3]; }
uint32_t prev_vertex(const std::vector<glm::uvec3>& t, uint32_t c) { return t[c / 3][(c % 3 + 2) % 3]; }

/// The half-edges of the triangles; false when one directed edge is in two triangles.
bool make_half_edges(size_t n, const std::vector<glm::uvec3>& t, HalfEdges& h) {
  h.offsets.assign(n + 1, 0);
  for (const glm::uvec3& f : t)
    for (int i = 0; i < 3; ++i) ++h.offsets[f[i] + 1];
  for (size_t v = 0; v < n; ++v) h.offsets[v + 1] += h.offsets[v];
  h.out.resize(3 * t.size());
  std::vector<uint32_t> fill(h.offsets.begin(), h.offsets.end() - 1);
  for (uint32_t c = 0; c < uint32_t(3 * t.size()); ++c)
    h.out[fill[corner_vertex(t, c)]++] = {next_vertex(t, c), c};
  for (size_t v = 0; v < n; ++v) {
    Outgoing* first = h.out.data() + h.offsets[v];
    Outgoing* last = h.out.data() + h.offsets[v + 1];
    std::sort(first, last, [](const Outgoing& a, const Outgoing& b) {
      return a.to != b.to ? a.to < b.to : a.corner < b.corner;
    });
    for (Outgoing* o = first; o + 1 < last; ++o)
      if (o->to == (o + 1)->to) return false;
  }
  return true;
}

/// Whether the triangles around v are one fan: walked from one of them across the edges
/// they share, both ways, every one is reached. (Every directed edge is in one triangle, so
/// the triangles around v make chains and cycles; one of them must hold all.)
bool one_fan(uint32_t v, const std::vector<glm::uvec3>& t, const HalfEdges& h) {
  const uint32_t k = h.offsets[v + 1] - h.offsets[v];
  if (k == 0) return true;
  const uint32_t start = h.out[h.offsets[v]].corner;  // a corner at v
  uint32_t reached = 1;
  // Forward: the triangle across the edge v -> w has the half-edge w -> v.
  for (uint32_t c = start;;) {
    const uint32_t across = h.find(next_vertex(t, c), v);
    if (across == kNoCorner) break;
    c = 3 * (across / 3) + (across % 3 + 1) % 3;  // the corner at v of that triangle
    if (c == start) return reached == k;          // a closed fan
    if (++reached > k) return false;
  }
  // Backward: the triangle across the edge u -> v has the half-edge v -> u, leaving v.
  for (uint32_t c = start;;) {
    const uint32_t across = h.find(v, prev_vertex(t, c));
    if (across == kNoCorner) break;
    c = across;
    if (++reached > k) return false;
  }
  return reached == k;
}

}  // namespace

std::vector<glm::uvec3> fan_triangles(const MeshFile& f) {
  size_t n = 0, begin = 0;
  for (const size_t end : f.ends) n += end - begin - 2, begin = end;
  std::vector<glm::uvec3> t;
  t.reserve(n);
  begin = 0;
  for (const size_t end : f.ends) {
    for (size_t i = begin + 1; i + 1 < end; ++i)
      t.emplace_back(f.corners[begin], f.corners[i], f.corners[i + 1]);
    begin = end;
  }
  return t;
}

bool pair_edges(size_t n_vertices, const std::vector<glm::uvec3>& t, std::vector<SoupEdge>& edges) {
  edges.clear();
  HalfEdges h;
  if (!make_half_edges(n_vertices, t, h)) return false;
  for (uint32_t v = 0; v < uint32_t(n_vertices); ++v)
    if (!one_fan(v, t, h)) return false;
  // Each edge as the first corner that has it makes it (corners in order: faces in order,
  // and in each face the edges 0 -> 1, 1 -> 2, 2 -> 0, as OpenMesh's add_face makes them).
  edges.reserve(3 * t.size() / 2 + 1);
  for (uint32_t c = 0; c < uint32_t(3 * t.size()); ++c) {
    const uint32_t a = corner_vertex(t, c), b = next_vertex(t, c);
    const uint32_t opposite = h.find(b, a);
    if (opposite != kNoCorner && opposite < c) continue;
    edges.push_back({a, b, c / 3, opposite == kNoCorner ? SoupEdge::kNoFace : opposite / 3});
  }
  return true;
}

}  // namespace inkline
