#include "core/mesh_geometry.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <utility>

namespace inkline {
namespace {

bool complete(const EdgeIndex& x, size_t n_vertices, size_t n_edges) {
  const size_t offsets = x.vertex_edge_offsets.empty() && n_vertices == 0 ? 1 : x.vertex_edge_offsets.size();
  return offsets == n_vertices + 1 && x.vertex_edges.size() == 2 * n_edges &&
         x.by_sharpness.size() == n_edges;
}

// Sharper first; ties by index, so that the order is a function of the edges alone.
auto sharper(const MeshGeometry& g) {
  return [&g](uint32_t a, uint32_t b) {
    const double ka = sharpness_key(g.edges[a]), kb = sharpness_key(g.edges[b]);
    return ka < kb || (ka == kb && a < b);
  };
}

// The edges first .. end-1 in sharper(g)'s order, by a stable LSD radix sort of each key's
// bits from the edges in index order (so ties stay by index): linear, where std::sort with
// sharper() took most of loading a million-face mesh (and a deforming mesh sorts its edges
// every frame: about a quarter of std::sort's time on the 28 000 edges of a 96 × 96 wave).
// Each key moves with its edge (no look-ups out of order), the digits' counts are made in
// one pass, and a digit all keys share is skipped.
std::vector<uint32_t> sharpness_order(const MeshGeometry& g, size_t first, size_t end) {
  struct Item {
    uint32_t lo, hi;  // the key's low and high 32 bits
    uint32_t edge;
  };
  constexpr int kDigitBits = 11, kDigits = (64 + kDigitBits - 1) / kDigitBits;
  constexpr uint64_t kDigitMask = (uint64_t(1) << kDigitBits) - 1;
  constexpr size_t kBuckets = size_t(1) << kDigitBits;
  const size_t n = end - first;
  std::vector<Item> items(n), scratch(n);
  std::vector<uint32_t> count(kDigits * kBuckets, 0);
  auto key_of = [](const Item& it) { return uint64_t(it.hi) << 32 | it.lo; };
  for (size_t i = 0; i < n; ++i) {
    double k = sharpness_key(g.edges[first + i]);
    if (k == 0.0) k = 0.0;  // -0 and +0 are one key, as sharper() has it
    const uint64_t bits = std::bit_cast<uint64_t>(k), sign = uint64_t(1) << 63;
    const uint64_t key = bits & sign ? ~bits : bits | sign;  // unsigned order = the doubles'
    items[i] = {uint32_t(key), uint32_t(key >> 32), uint32_t(first + i)};
    for (int d = 0; d < kDigits; ++d) ++count[d * kBuckets + ((key >> (d * kDigitBits)) & kDigitMask)];
  }
  for (int d = 0; d < kDigits && n > 0; ++d) {
    uint32_t* start = count.data() + d * kBuckets;
    const int shift = d * kDigitBits;
    if (start[(key_of(items[0]) >> shift) & kDigitMask] == n) continue;  // one digit for all
    uint32_t sum = 0;
    for (size_t b = 0; b < kBuckets; ++b) sum += std::exchange(start[b], sum);
    for (const Item& it : items) scratch[start[(key_of(it) >> shift) & kDigitMask]++] = it;
    items.swap(scratch);
  }
  scratch = {};  // given back first: sorting is where loading needs the most memory
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = items[i].edge;
  return order;
}

// Adds the vertices from fv and the edges from fe to x, complete before them; false when a
// new edge touches an old vertex (x is then left incomplete).
bool extend(EdgeIndex& x, const MeshGeometry& g, size_t fv, size_t fe) {
  const size_t nv = g.positions.size(), ne = g.n_edges();
  std::vector<uint32_t> degree(nv - fv, 0);
  for (size_t e = fe; e < ne; ++e) {
    const MeshEdge& edge = g.edges[e];
    if (edge.v0 < fv || edge.v1 < fv || edge.v0 >= nv || edge.v1 >= nv) return false;
    ++degree[edge.v0 - fv], ++degree[edge.v1 - fv];
  }
  if (x.vertex_edge_offsets.empty()) x.vertex_edge_offsets.push_back(0);
  if (x.vertex_edge_offsets.capacity() < nv + 1)  // grown at least twofold: mesh by mesh, linear
    x.vertex_edge_offsets.reserve(std::max(nv + 1, 2 * x.vertex_edge_offsets.capacity()));
  for (size_t v = fv; v < nv; ++v) x.vertex_edge_offsets.push_back(x.vertex_edge_offsets.back() + degree[v - fv]);
  x.vertex_edges.resize(2 * ne);
  degree = {};
  std::vector<uint32_t> next(x.vertex_edge_offsets.begin() + fv, x.vertex_edge_offsets.end() - 1);
  for (size_t e = fe; e < ne; ++e) {  // by index, so each vertex's edges are too
    x.vertex_edges[next[g.edges[e].v0 - fv]++] = uint32_t(e);
    x.vertex_edges[next[g.edges[e].v1 - fv]++] = uint32_t(e);
  }
  next = {};
  const size_t old = x.by_sharpness.size();
  std::vector<uint32_t> added = sharpness_order(g, fe, ne);
  if (old == 0)
    x.by_sharpness = std::move(added);
  else
    x.by_sharpness.insert(x.by_sharpness.end(), added.begin(), added.end());
  std::inplace_merge(x.by_sharpness.begin(), x.by_sharpness.begin() + old, x.by_sharpness.end(), sharper(g));
  return true;
}

}  // namespace

bool has_edge_index(const MeshGeometry& g) {
  return complete(g.edge_index, g.positions.size(), g.n_edges());
}

EdgeIndex make_edge_index(const MeshGeometry& g) {
  EdgeIndex x;
  if (!extend(x, g, 0, 0)) return {};  // an edge names a vertex g does not have
  return x;
}

void extend_edge_index(MeshGeometry& g, size_t first_vertex, size_t first_edge) {
  EdgeIndex& x = g.edge_index;
  const bool before = first_vertex <= g.positions.size() && first_edge <= g.n_edges() &&
                      complete(x, first_vertex, first_edge);
  if (!before || !extend(x, g, first_vertex, first_edge)) x = make_edge_index(g);
}

void sort_by_sharpness(MeshGeometry& g) {
  const size_t n = g.edges.size();
  if (n == 0 || g.edge_index.by_sharpness.size() != n) return;  // nothing, or no index, to sort
  g.edge_index.by_sharpness = sharpness_order(g, 0, n);
}

}  // namespace inkline
