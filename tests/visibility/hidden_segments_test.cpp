// Hidden segments: the complement of the visible ones, edge by edge, at the extremes.
#include "visibility/hidden_segments.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scene/procedural_mesh.h"
#include "silhouette/detect_edges.h"
#include "support/scenes.h"
#include "visibility/exact_visibility.h"

namespace inkline {
namespace {

Camera ortho(const MeshGeometry& g, glm::dvec3 eye) {
  Camera cam = test::look_at(g, eye, glm::dvec3(0.0), 400, 400);
  cam.orthographic = true;
  cam.ortho_height = 2.0;
  return cam;
}

double length(const std::vector<Segment>& s) {
  double L = 0.0;
  for (const Segment& x : s) L += glm::length(x.b - x.a);
  return L;
}

DetectOptions with_hidden() {
  DetectOptions o;
  o.hidden = true;
  return o;
}

// Every feature of a cube seen from a corner is visible whole: nothing hidden; its back
// edges are hidden whole, end to end (edge parameters 0 and 1, so they chain at vertices).
TEST(hidden_segments, cube_from_a_corner) {
  const MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  const Camera cam = ortho(g, {3, -3, 3});
  const DetectedEdges d = detect_edges(g, cam, with_hidden());
  EXPECT_TRUE(hidden_segments(g, cam, d.features, exact_visibility(g, cam, d.features)).empty());
  const std::vector<Segment> h = hidden_segments(g, cam, d.sharp, exact_visibility(g, cam, d.sharp));
  ASSERT_EQ(h.size(), 3u);
  for (const Segment& s : h) {
    EXPECT_EQ(s.ta, 0.0);
    EXPECT_EQ(s.tb, 1.0);
    EXPECT_EQ(s.kind, EdgeKind::Crease);
    EXPECT_TRUE(s.neighbours.empty());
  }
}

// An edge fully behind another mesh is one hidden segment of its whole length; the
// complement of nothing visible is the edge clipped to the image.
TEST(hidden_segments, fully_occluded) {
  const MeshGeometry g = test::geometry_of({{make_cube(0.5)}, {make_cube(1.5), 1.0, {0, -2, 0}}});
  const Camera cam = ortho(g, {0, -6, 0});
  const DetectedEdges d = detect_edges(g, cam);
  std::vector<FeatureEdge> small;
  for (const FeatureEdge& f : d.features)
    if (g.edge_mesh[f.edge] == 0) small.push_back(f);
  ASSERT_EQ(small.size(), 4u);  // the small cube's front square
  EXPECT_TRUE(exact_visibility(g, cam, small).empty());
  const std::vector<Segment> h = hidden_segments(g, cam, small, {});
  ASSERT_EQ(h.size(), 4u);
  EXPECT_NEAR(length(h), 4 * 0.5 * 400 / 2.0, 1e-9);
}

// Seen from the front, the cube's four edges along the view are seen end-on: no segment;
// the four of its back square project onto the front square.
TEST(hidden_segments, edges_seen_end_on_give_none) {
  const MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  const Camera cam = ortho(g, {0, -3, 0});
  const DetectedEdges d = detect_edges(g, cam, with_hidden());
  ASSERT_EQ(d.sharp.size(), 8u);  // all edges but the front square's are between back faces
  const std::vector<Segment> h = hidden_segments(g, cam, d.sharp, {});
  EXPECT_EQ(h.size(), 4u);
  for (const Segment& s : h) EXPECT_NEAR(glm::length(s.b - s.a), 200.0, 1e-9);
}

// Visible pieces in the middle and at one end leave the rest, ending exactly where they do.
TEST(hidden_segments, complement_of_pieces) {
  const MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  const Camera cam = ortho(g, {3, -3, 3});
  const DetectedEdges d = detect_edges(g, cam);
  const FeatureEdge f = d.features[0];
  Segment v0, v1;
  v0.edge = v1.edge = f.edge;
  v0.ta = 0.0, v0.tb = 0.25;
  v1.ta = 0.5, v1.tb = 0.75;
  const std::vector<Segment> h = hidden_segments(g, cam, {f}, {v1, v0});
  ASSERT_EQ(h.size(), 2u);
  EXPECT_NEAR(h[0].ta, 0.25, 1e-12);
  EXPECT_NEAR(h[0].tb, 0.5, 1e-12);
  EXPECT_NEAR(h[1].ta, 0.75, 1e-12);
  EXPECT_EQ(h[1].tb, 1.0);
}

// Degenerate geometry: an edge of zero length and a zero-area face give no segment and no
// NaN; an edge partly outside the image is clipped to it.
TEST(hidden_segments, degenerate_and_clipped) {
  MeshGeometry g;
  g.positions = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {-5, 0, 0.2}, {5, 0, 0.2}};
  g.faces = {{0, 1, 2}};
  g.face_normals = {{0, 0, 1}};
  g.edges = {{0, 1, 0, MeshEdge::kNoFace, 1.0}, {3, 4, MeshEdge::kNoFace, MeshEdge::kNoFace, 1.0}};
  g.edge_mesh = {0, 0};
  Camera cam;
  cam.eye = {0, 0, 3};
  cam.up = {0, 1, 0};
  cam.orthographic = true;
  cam.ortho_height = 2.0;
  cam.near_plane = 0.1;
  cam.far_plane = 10.0;
  cam.width = cam.height = 100;
  const std::vector<Segment> h = hidden_segments(g, cam, {{0, EdgeKind::Border}, {1, EdgeKind::Border}}, {});
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].edge, 1u);
  EXPECT_NEAR(h[0].a.x, 0.0, 1e-9);
  EXPECT_NEAR(h[0].b.x, 100.0, 1e-9);
  EXPECT_TRUE(std::isfinite(h[0].ta) && std::isfinite(h[0].tb) && std::isfinite(h[0].za));
}

}  // namespace
}  // namespace inkline
