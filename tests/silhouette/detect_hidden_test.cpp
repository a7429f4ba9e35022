// DetectOptions::hidden: the sharp edges between two back faces, for the hidden layer.
#include <gtest/gtest.h>

#include "scene/procedural_mesh.h"
#include "silhouette/detect_edges.h"
#include "support/scenes.h"

namespace inkline {
namespace {

// Seen from a corner, a cube's three back faces meet in its three back edges: sharp (90°),
// never visible, and the hidden lines of a technical drawing.
TEST(detect_hidden, cube_back_edges_are_sharp) {
  const MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  const Camera cam = test::look_at(g, {2.5, -2.5, 1.8});
  DetectOptions opt;
  EXPECT_TRUE(detect_edges(g, cam, opt).sharp.empty());  // off by default
  opt.hidden = true;
  const DetectedEdges d = detect_edges(g, cam, opt);
  ASSERT_EQ(d.sharp.size(), 3u);
  EXPECT_EQ(d.features.size(), 9u);  // the visible features do not change
  for (const FeatureEdge& f : d.sharp) {
    EXPECT_EQ(f.kind, EdgeKind::Crease);
    const MeshEdge& e = g.edges[f.edge];
    const glm::dvec3 m = (g.positions[e.v0] + g.positions[e.v1]) * 0.5;
    EXPECT_LT(glm::dot(m, cam.eye), 0.0);  // on the far side of the cube
  }
  for (size_t i = 1; i < d.sharp.size(); ++i) EXPECT_LT(d.sharp[i - 1].edge, d.sharp[i].edge);
}

// Only when creases are drawn; blunter than the crease angle is not sharp; randomized
// detection finds the same.
TEST(detect_hidden, follows_kinds_and_angle_and_method) {
  const MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  const Camera cam = test::look_at(g, {2.5, -2.5, 1.8});
  DetectOptions opt;
  opt.hidden = true;
  opt.kinds = EdgeKind::Silhouette | EdgeKind::Border;
  EXPECT_TRUE(detect_edges(g, cam, opt).sharp.empty());
  opt.kinds = EdgeKind::All;
  opt.crease_angle_deg = 91.0;
  EXPECT_TRUE(detect_edges(g, cam, opt).sharp.empty());
  opt.crease_angle_deg = 60.0;
  opt.method = DetectMethod::Random;
  const DetectedEdges r = detect_edges(g, cam, opt, {0u}, 7);
  EXPECT_EQ(r.sharp.size(), 3u);
}

// A sphere is smooth: no sharp edge anywhere.
TEST(detect_hidden, smooth_mesh_has_none) {
  const MeshGeometry g = test::geometry_of({{make_uv_sphere(0.5, 32, 16)}});
  DetectOptions opt;
  opt.hidden = true;
  EXPECT_TRUE(detect_edges(g, test::look_at(g, {2.5, -2.5, 1.8}), opt).sharp.empty());
}

}  // namespace
}  // namespace inkline
