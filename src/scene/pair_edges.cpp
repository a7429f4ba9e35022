#include "scene/pair_edges.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace inkline {
namespace {

/// No corner: a half-edge the soup does not have.
constexpr uint32_t kNoCorner = 0xffffffffu;

/// A half-edge leaving a vertex: where it goes and the corner (3 × face + i) it leaves from.
struct Outgoing {
  uint32_t to, corner;
};

/// Rows of at most this many half-edges are searched in order; longer ones are sorted and
/// searched by halves (a vertex has at most limits::kMaxFacesPerVertex).
constexpr std::ptrdiff_t kShortRow = 16;

/// The half-edges leaving each vertex, as compressed rows (the long ones sorted by where
/// they go).
struct HalfEdges {
  std::vector<uint32_t> offsets;  // n_vertices + 1
  std::vector<Outgoing> out;      // 3 per triangle

  /// The corner of the half-edge a -> b, or kNoCorner.
  uint32_t find(uint32_t a, uint32_t b) const {
    const Outgoing* first = out.data() + offsets[a];
    const Outgoing* last = out.data() + offsets[a + 1];
    if (last - first <= kShortRow) {
      for (const Outgoing* o = first; o != last; ++o)
        if (o->to == b) return o->corner;
      return kNoCorner;
    }
    const Outgoing* it =
        std::lower_bound(first, last, b, [](const Outgoing& o, uint32_t v) { return o.to < v; });
    return it != last && it->to == b ? it->corner : kNoCorner;
  }
};

uint32_t corner_vertex(const std::vector<glm::uvec3>& t, uint32_t c) { return t[c / 3][c % 3]; }
uint32_t next_vertex(const std::vector<glm::uvec3>& t, uint32_t c) { return t[c / 3][(c % 3 + 1) % 3]; }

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
    if (last - first <= kShortRow) {
      for (Outgoing* o = first; o != last; ++o)
        for (Outgoing* p = o + 1; p != last; ++p)
          if (o->to == p->to) return false;
      continue;
    }
    std::sort(first, last, [](const Outgoing& a, const Outgoing& b) { return a.to < b.to; });
    for (Outgoing* o = first; o + 1 < last; ++o)
      if (o->to == (o + 1)->to) return false;
  }
  return true;
}

/// The corner whose half-edge is each corner's half-edge reversed (the triangle across
/// it), or kNoCorner on a border: one look-up a corner, after which h is not needed.
std::vector<uint32_t> opposite_corners(const std::vector<glm::uvec3>& t, const HalfEdges& h) {
  std::vector<uint32_t> opposite(3 * t.size());
  for (uint32_t c = 0; c < uint32_t(opposite.size()); ++c)
    opposite[c] = h.find(next_vertex(t, c), corner_vertex(t, c));
  return opposite;
}

/// The corner of c's triangle after c (3 × face + i: i + 1 mod 3) and before it.
uint32_t next_corner(uint32_t c) { return c % 3 == 2 ? c - 2 : c + 1; }
uint32_t prev_corner(uint32_t c) { return c % 3 == 0 ? c + 2 : c - 1; }

/// Whether the k triangles around the vertex of corner `start` are one fan: walked from
/// start across the edges they share, both ways, every one is reached. (Every directed edge
/// is in one triangle, so the triangles around a vertex make chains and cycles; one of them
/// must hold all.)
bool one_fan(uint32_t start, uint32_t k, const std::vector<uint32_t>& opposite) {
  uint32_t reached = 1;
  // Forward: across the edge v -> w of corner c, the triangle with w -> v, at its next corner.
  for (uint32_t c = start;;) {
    const uint32_t across = opposite[c];
    if (across == kNoCorner) break;
    c = next_corner(across);
    if (c == start) return reached == k;  // a closed fan
    if (++reached > k) return false;
  }
  // Backward: across the edge u -> v of the corner before c, the triangle with v -> u, at v.
  for (uint32_t c = start;;) {
    const uint32_t across = opposite[prev_corner(c)];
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
  std::vector<uint32_t> opposite, degree, start;
  {
    HalfEdges h;
    if (!make_half_edges(n_vertices, t, h)) return false;
    opposite = opposite_corners(t, h);
    degree.resize(n_vertices);
    start.resize(n_vertices);
    for (size_t v = 0; v < n_vertices; ++v) {
      degree[v] = h.offsets[v + 1] - h.offsets[v];
      start[v] = degree[v] == 0 ? kNoCorner : h.out[h.offsets[v]].corner;
    }
  }
  for (size_t v = 0; v < n_vertices; ++v)
    if (degree[v] > 0 && !one_fan(start[v], degree[v], opposite)) return false;
  // Each edge as the first corner that has it makes it (corners in order: faces in order,
  // and in each face the edges 0 -> 1, 1 -> 2, 2 -> 0, as OpenMesh's add_face makes them).
  edges.reserve(3 * t.size() / 2 + 1);
  for (uint32_t c = 0; c < uint32_t(3 * t.size()); ++c) {
    const uint32_t o = opposite[c];
    if (o != kNoCorner && o < c) continue;
    edges.push_back({corner_vertex(t, c), next_vertex(t, c), c / 3,
                     o == kNoCorner ? SoupEdge::kNoFace : o / 3});
  }
  return true;
}

}  // namespace inkline
