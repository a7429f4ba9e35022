#include "silhouette/detect_edges.h"

#include <gtest/gtest.h>

#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;
using inkline::test::geometry_of;
using inkline::test::look_at;

// A cube seen from a corner direction shows 3 faces: its outline is a hexagon of 6
// silhouette edges, and the 3 edges between the visible faces are creases (90° > 60°).
TEST(detect_edges, cube_from_a_corner) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  ASSERT_EQ(g.n_edges(), 18u);  // 12 sides + 6 face diagonals
  const DetectedEdges d = detect_edges(g, look_at(g, {2.5, -2.5, 1.8}));
  EXPECT_EQ(d.silhouette, 6u);
  EXPECT_EQ(d.crease, 3u);
  EXPECT_EQ(d.border, 0u);
  EXPECT_EQ(d.features.size(), 9u);
}

TEST(detect_edges, crease_angle_threshold) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8});
  EXPECT_EQ(detect_edges(g, cam, {EdgeKind::All, 89.0}).crease, 3u);
  EXPECT_EQ(detect_edges(g, cam, {EdgeKind::All, 91.0}).crease, 0u);
}

TEST(detect_edges, kinds_select_features_but_all_are_counted) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const DetectedEdges d = detect_edges(g, look_at(g, {2.5, -2.5, 1.8}), {EdgeKind::Crease, 60.0});
  EXPECT_EQ(d.silhouette, 6u);
  ASSERT_EQ(d.features.size(), 3u);
  for (const auto& f : d.features) EXPECT_EQ(f.kind, EdgeKind::Crease);
}

TEST(detect_edges, open_plane_has_border_edges_only) {
  const MeshGeometry g = geometry_of({{make_plane(1.0, 4)}});
  const DetectedEdges d = detect_edges(g, look_at(g, {0.5, -2.0, 1.5}));
  EXPECT_EQ(d.border, 16u);
  EXPECT_EQ(d.silhouette, 0u);
  EXPECT_EQ(d.crease, 0u);
}

// A face seen exactly edge-on (dot = 0) is back-facing, so the cube's side faces that are
// edge-on from straight above make the top square the silhouette; nothing is undefined.
TEST(detect_edges, edge_on_faces_are_back_facing) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  Camera cam = look_at(g, {0.0, 0.0, 3.0});
  cam.up = {0.0, 1.0, 0.0};
  cam.orthographic = true;
  const DetectedEdges d = detect_edges(g, cam);
  EXPECT_EQ(d.silhouette, 4u);  // the top square's sides, between top (front) and sides
  EXPECT_EQ(d.crease, 0u);
}

// Known counts on a real mesh from the foundation issue's camera.
TEST(detect_edges, triceratops_known_counts) {
  auto g = inkline::test::sample_geometry("triceratops");
  if (!g) GTEST_SKIP() << "samples/meshes/triceratops.off missing: run samples/fetch-meshes.sh";
  EXPECT_EQ(g->n_faces(), 5660u);
  EXPECT_EQ(g->n_edges(), 8490u);
  const DetectedEdges d = detect_edges(*g, inkline::test::foundation_camera(*g));
  EXPECT_EQ(d.silhouette, 771u);
  EXPECT_EQ(d.crease, 117u);
  EXPECT_EQ(d.border, 0u);
}
