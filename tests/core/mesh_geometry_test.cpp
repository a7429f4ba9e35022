// The edge index of MeshGeometry: the edges around each vertex and the sharpness order,
// made where the geometry is built, extended mesh by mesh, kept by posing.
#include "core/mesh_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "animate/pose_geometry.h"
#include "core/random.h"
#include "scene/build_geometry.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;

namespace {

// Every edge in the rows of both its ends and nowhere else, each row by index; the sharpness
// order a permutation sorted by (key, index).
void expect_consistent(const MeshGeometry& g) {
  ASSERT_TRUE(has_edge_index(g));
  const EdgeIndex& x = g.edge_index;
  std::vector<int> seen(g.n_edges(), 0);
  for (size_t v = 0; v < g.positions.size(); ++v) {
    ASSERT_LE(x.vertex_edge_offsets[v], x.vertex_edge_offsets[v + 1]);
    for (uint32_t k = x.vertex_edge_offsets[v]; k < x.vertex_edge_offsets[v + 1]; ++k) {
      const MeshEdge& e = g.edges[x.vertex_edges[k]];
      EXPECT_TRUE(e.v0 == v || e.v1 == v) << "edge " << x.vertex_edges[k] << " at vertex " << v;
      ++seen[x.vertex_edges[k]];
      if (k > x.vertex_edge_offsets[v]) {
        EXPECT_LT(x.vertex_edges[k - 1], x.vertex_edges[k]);
      }
    }
  }
  for (size_t e = 0; e < g.n_edges(); ++e) EXPECT_EQ(seen[e], 2) << e;
  std::vector<uint32_t> sorted = x.by_sharpness;
  std::sort(sorted.begin(), sorted.end());
  for (size_t e = 0; e < sorted.size(); ++e) ASSERT_EQ(sorted[e], e);
  for (size_t k = 1; k < x.by_sharpness.size(); ++k) {
    const uint32_t a = x.by_sharpness[k - 1], b = x.by_sharpness[k];
    const double ka = sharpness_key(g.edges[a]), kb = sharpness_key(g.edges[b]);
    EXPECT_TRUE(ka < kb || (ka == kb && a < b)) << k;
  }
}

}  // namespace

TEST(edge_index, made_with_the_geometry_and_extended_mesh_by_mesh) {
  const MeshGeometry g = test::geometry_of(
      {{make_uv_sphere(0.5, 24, 12)}, {make_plane(1.0, 3), 1.0, {2, 0, 0}}, {make_cube(1.0), 0.5, {0, 2, 0}}});
  expect_consistent(g);
  // Extended mesh by mesh, it is what one made from scratch is.
  const EdgeIndex whole = make_edge_index(g);
  EXPECT_EQ(g.edge_index.vertex_edge_offsets, whole.vertex_edge_offsets);
  EXPECT_EQ(g.edge_index.vertex_edges, whole.vertex_edges);
  EXPECT_EQ(g.edge_index.by_sharpness, whole.by_sharpness);
  // The plane's 12 border edges come first, then the cube's creases (90°).
  for (size_t k = 0; k < 12; ++k) EXPECT_EQ(g.edges[g.edge_index.by_sharpness[k]].f1, MeshEdge::kNoFace);
  EXPECT_NE(g.edges[g.edge_index.by_sharpness[12]].f1, MeshEdge::kNoFace);
  EXPECT_NEAR(g.edges[g.edge_index.by_sharpness[12]].normal_cos, 0.0, 1e-12);
  // 12 bytes an edge and 4 a vertex, and no more.
  EXPECT_EQ(g.edge_index.vertex_edges.size() + g.edge_index.by_sharpness.size(), 3 * g.n_edges());
  EXPECT_EQ(g.edge_index.vertex_edge_offsets.size(), g.positions.size() + 1);
}

TEST(edge_index, geometry_built_by_hand_has_none_until_made) {
  MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  g.edge_index = {};
  EXPECT_FALSE(has_edge_index(g));
  g.edge_index = make_edge_index(g);
  expect_consistent(g);
  extend_edge_index(g, 3, 5);  // not what the index was made for: made again whole
  expect_consistent(g);
  MeshGeometry empty;
  EXPECT_TRUE(has_edge_index(empty));
  MeshGeometry bad = g;
  bad.edges[0].v1 = uint32_t(bad.positions.size());  // names a vertex g does not have
  EXPECT_TRUE(make_edge_index(bad).by_sharpness.empty());
}

// Posing keeps the topology, so the index; a motion that changes the angles between normals
// sorts the sharpness order again.
TEST(edge_index, kept_by_posing) {
  const MeshGeometry rest = test::geometry_of({{make_uv_sphere(0.5, 24, 12)}, {make_cube(1.0), 1.0, {3, 0, 0}}});
  const MeshGeometry turned =
      animate::pose_geometry(rest, {glm::rotate(glm::dmat4(1.0), 1.0, glm::dvec3(0, 0, 1)), glm::dmat4(1.0)});
  EXPECT_EQ(turned.edge_index.vertex_edges, rest.edge_index.vertex_edges);
  EXPECT_EQ(turned.edge_index.by_sharpness, rest.edge_index.by_sharpness);
  const MeshGeometry squashed =
      animate::pose_geometry(rest, {glm::scale(glm::dmat4(1.0), glm::dvec3(1, 1, 0.2)), glm::dmat4(1.0)});
  expect_consistent(squashed);
  EXPECT_EQ(squashed.edge_index.vertex_edges, rest.edge_index.vertex_edges);
  EXPECT_NE(squashed.edge_index.by_sharpness, rest.edge_index.by_sharpness);
  EXPECT_EQ(squashed.edge_index.by_sharpness, make_edge_index(squashed).by_sharpness);
}

// Sorting again gives the order made from scratch (sharpness key, then index), whatever the
// keys: ties, -0 and +0, NaN (flat), borders, and keys of every sign and size.
TEST(edge_index, sorting_again_is_the_order_made_from_scratch) {
  MeshGeometry g = test::geometry_of({{make_uv_sphere(0.5, 24, 12)}, {make_plane(1.0, 4), 1.0, {3, 0, 0}}});
  SplitMix64 rng(7);
  const double specials[] = {0.0, -0.0, 1.0, -1.0, std::nan(""), 1e-300, -1e-300, 0.5, 0.5, -0.75};
  for (size_t e = 0; e < g.edges.size(); ++e) {
    if (g.edges[e].f1 == MeshEdge::kNoFace) continue;  // borders stay first
    const uint64_t r = rng.next();
    g.edges[e].normal_cos = r % 3 == 0 ? specials[r % 10] : rng.uniform_pm1();
  }
  sort_by_sharpness(g);
  expect_consistent(g);
  EXPECT_EQ(g.edge_index.by_sharpness, make_edge_index(g).by_sharpness);
  std::vector<uint32_t> reference(g.edges.size());
  for (uint32_t e = 0; e < reference.size(); ++e) reference[e] = e;
  std::sort(reference.begin(), reference.end(), [&](uint32_t a, uint32_t b) {
    const double ka = sharpness_key(g.edges[a]), kb = sharpness_key(g.edges[b]);
    return ka < kb || (ka == kb && a < b);
  });
  EXPECT_EQ(g.edge_index.by_sharpness, reference);
  MeshGeometry empty;
  sort_by_sharpness(empty);  // nothing to sort
  EXPECT_TRUE(empty.edge_index.by_sharpness.empty());
}

TEST(edge_index, sharpness_order_is_the_comparison_sort_with_ties_nans_and_signed_zeros) {
  // The radix sort against std::sort by (key, index) on many ties, -0 and +0, NaNs (flat)
  // and borders; made whole and extended mesh by mesh; few edges and many.
  for (const int n : {5000, 300000}) {
    SCOPED_TRACE(n);
    MeshGeometry g;
    g.positions.assign(4, glm::dvec3(0.0));
    SplitMix64 rng(5);
    const double values[] = {-0.0, 0.0, std::nan(""), 0.5, -1.0, 1.0};
    for (int e = 0; e < n; ++e) {
      MeshEdge edge;
      edge.v0 = uint32_t(e < n / 2 ? 0 : 2), edge.v1 = edge.v0 + 1;
      edge.f0 = 0;
      const uint64_t r = rng.next() % 8;
      edge.f1 = r == 7 ? MeshEdge::kNoFace : 1;
      edge.normal_cos = r < 6 ? values[r] : rng.uniform_pm1();
      g.edges.push_back(edge);
    }
    std::vector<uint32_t> want(g.edges.size());
    for (size_t e = 0; e < want.size(); ++e) want[e] = uint32_t(e);
    std::sort(want.begin(), want.end(), [&](uint32_t a, uint32_t b) {
      const double ka = sharpness_key(g.edges[a]), kb = sharpness_key(g.edges[b]);
      return ka < kb || (ka == kb && a < b);
    });
    EXPECT_EQ(make_edge_index(g).by_sharpness, want);
    MeshGeometry halves = g;
    halves.edges.resize(size_t(n / 2));
    halves.positions.resize(2);
    halves.edge_index = make_edge_index(halves);
    halves.positions = g.positions, halves.edges = g.edges;
    extend_edge_index(halves, 2, size_t(n / 2));
    EXPECT_EQ(halves.edge_index.by_sharpness, want);
    sort_by_sharpness(halves);
    EXPECT_EQ(halves.edge_index.by_sharpness, want);
  }
}
