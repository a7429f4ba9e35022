// A mesh's vertices at new places (a deforming mesh): what depends on them made again exactly
// as the geometry was built, the topology and the other meshes kept.
#include "animate/deform_geometry.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "scene/procedural_mesh.h"
#include "scene/wave_surface.h"
#include "support/scenes.h"

using namespace inkline;
using namespace inkline::animate;

namespace {

WaveOptions waves() {
  WaveOptions o;
  o.cells = 16;
  o.amplitude = 0.1;
  return o;
}

// The wave at t placed as geometry_of places mesh 1 of {cube, wave}: offset (0, 0, 1).
std::vector<glm::dvec3> placed(const WaveOptions& o, double t) {
  std::vector<glm::dvec3> p = wave_positions(o, t);
  for (glm::dvec3& v : p) v += glm::dvec3(0, 0, 1);
  return p;
}

}  // namespace

// The positions the geometry was built from give it back bit for bit: normals, cosines, the
// sharpness order and the box are made as append_geometry makes them.
TEST(deform_geometry, its_own_positions_give_the_geometry_back_exactly) {
  const WaveOptions o = waves();
  const MeshGeometry built = test::geometry_of({{make_cube(1.0)}, {make_wave(o, 0.3), 1.0, {0, 0, 1}}});
  MeshGeometry g = test::geometry_of({{make_cube(1.0)}, {make_wave(o, 1.1), 1.0, {0, 0, 1}}});
  const uint32_t first = 8;  // after the cube's vertices
  deform_geometry(g, {{1, first, placed(o, 0.3)}});
  EXPECT_EQ(g.positions, built.positions);
  EXPECT_EQ(g.faces, built.faces);
  EXPECT_EQ(g.face_normals, built.face_normals);
  ASSERT_EQ(g.edges.size(), built.edges.size());
  for (size_t e = 0; e < g.edges.size(); ++e) EXPECT_EQ(g.edges[e].normal_cos, built.edges[e].normal_cos) << e;
  EXPECT_EQ(g.edge_index.by_sharpness, built.edge_index.by_sharpness);
  EXPECT_EQ(g.edge_index.vertex_edges, built.edge_index.vertex_edges);
  EXPECT_EQ(g.bbox_min, built.bbox_min);
  EXPECT_EQ(g.bbox_max, built.bbox_max);
}

TEST(deform_geometry, the_other_meshes_and_the_topology_stay) {
  const WaveOptions o = waves();
  const MeshGeometry rest = test::geometry_of({{make_cube(1.0)}, {make_wave(o, 0.0), 1.0, {0, 0, 1}}});
  MeshGeometry g = rest;
  deform_geometry(g, {{1, 8, placed(o, 0.8)}});
  EXPECT_EQ(g.faces, rest.faces);
  EXPECT_EQ(g.face_mesh, rest.face_mesh);
  for (size_t f = 0; f < g.n_faces(); ++f) {
    if (g.face_mesh[f] == 0) {
      EXPECT_EQ(g.face_normals[f], rest.face_normals[f]);  // the cube
    } else {
      EXPECT_GT(g.face_normals[f].z, 0.0);  // the wave: towards +z
    }
  }
  for (size_t e = 0; e < g.n_edges(); ++e) {
    EXPECT_EQ(g.edges[e].v0, rest.edges[e].v0);
    EXPECT_EQ(g.edges[e].f1, rest.edges[e].f1);
    if (g.edge_mesh[e] == 0) {
      EXPECT_EQ(g.edges[e].normal_cos, rest.edges[e].normal_cos);
    }
  }
  for (size_t v = 0; v < 8; ++v) EXPECT_EQ(g.positions[v], rest.positions[v]);
  EXPECT_NE(g.positions, rest.positions);
  EXPECT_TRUE(has_edge_index(g));
  deform_geometry(g, {});  // nothing to do
  EXPECT_THROW(deform_geometry(g, {{1, 9, placed(o, 0.8)}}), InternalError);  // one vertex beyond
}
