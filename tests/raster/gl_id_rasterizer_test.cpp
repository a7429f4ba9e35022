#include "raster/gl_id_rasterizer.h"

#include <gtest/gtest.h>

#include <set>

#include "scene/procedural_mesh.h"
#include "silhouette/detect_edges.h"
#include "support/scenes.h"

using namespace inkline;
using namespace inkline::test;

// Every pixel holds 0, a face ID or a feature ID; the cube from a corner shows exactly its
// 6 front triangles and its 9 feature edges, and the background at the corners.
TEST(id_image, cube_ids_are_exact) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8});
  const DetectedEdges d = detect_edges(g, cam);
  GlIdRasterizer r(g);
  const IdImage img = r.render(cam, d.features, 1.0);
  ASSERT_EQ(img.width, 512);
  ASSERT_EQ(img.n_faces, 12u);
  std::set<uint32_t> faces, features;
  size_t object_px = 0, back_px = 0;
  for (uint32_t id : img.ids) {
    ASSERT_LE(id, img.n_faces + d.features.size()) << "not an ID of this scene";
    if (id == 0) continue;
    ++object_px;
    if (img.is_feature(id)) {
      features.insert(id);
      continue;
    }
    if (is_front_facing(cam, g.face_normals[id - 1], g.positions[g.faces[id - 1][0]])) faces.insert(id);
    else ++back_px;
  }
  EXPECT_EQ(faces.size(), 6u);
  EXPECT_EQ(features.size(), 9u);
  // Polygon offset pushes steep front faces back further than the back faces behind them,
  // so a back face may win a pixel right at the outline, never more.
  EXPECT_LT(back_px, object_px / 200);
  EXPECT_EQ(img.at(0, 0), IdImage::kBackground);
  EXPECT_EQ(img.at(511, 511), IdImage::kBackground);
  EXPECT_EQ(img.at(-1, 5), IdImage::kBackground);  // outside reads as background
}

// The edges of the cube's hidden back faces, drawn as features, never win over the front
// faces; the front creases do.
TEST(id_image, hidden_edges_lose_the_depth_test) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8});
  // Every edge as a feature: the 3 edges meeting at the hidden corner must not show.
  std::vector<FeatureEdge> all;
  for (uint32_t i = 0; i < g.n_edges(); ++i) all.push_back({i, EdgeKind::Crease});
  GlIdRasterizer r(g);
  const IdImage img = r.render(cam, all, 1.0);
  std::set<uint32_t> shown;
  for (uint32_t id : img.ids)
    if (img.is_feature(id)) shown.insert(all[img.feature_index(id)].edge);
  const glm::dvec3 hidden_corner(-0.5, 0.5, -0.5);  // farthest from the eye
  for (uint32_t e : shown) {
    EXPECT_NE(g.positions[g.edges[e].v0], hidden_corner);
    EXPECT_NE(g.positions[g.edges[e].v1], hidden_corner);
  }
  EXPECT_GE(shown.size(), 9u);  // outline and front creases (and front diagonals)
}

// id-scale K renders K times the output size and keeps the scale for mapping back.
TEST(id_image, id_scale_sets_resolution) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  Camera cam = look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 300, 200);
  GlIdRasterizer r(g);
  const IdImage half = r.render(cam, {}, 0.5);
  EXPECT_EQ(half.width, 150);
  EXPECT_EQ(half.height, 100);
  const IdImage twice = r.render(cam, {}, 2.0);
  EXPECT_EQ(twice.width, 600);
  EXPECT_DOUBLE_EQ(twice.scale_y, 2.0);
}

// More than 2^24 faces: IDs use all four bytes and stay exact. 16.8 million triangles of a
// grid lie outside the view (clipped cheaply); the two triangles after them, whose IDs are
// above 2^24, cover the view and must read back as exactly those IDs.
TEST(id_image, ids_above_2_to_the_24_are_exact) {
  const int n = 2897;  // 2 n² = 16 785 218 > 2^24 = 16 777 216
  MeshGeometry g;
  g.positions.reserve(size_t(n + 1) * (n + 1) + 4);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) g.positions.push_back({100.0 + i * 1e-3, j * 1e-3, 0.0});
  g.faces.reserve(size_t(2) * n * n + 2);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1) + 1, d = c - 1;
      g.faces.push_back({a, b, c});
      g.faces.push_back({a, c, d});
    }
  const uint32_t q = uint32_t(g.positions.size());  // a quad filling the view
  for (glm::dvec3 p : {glm::dvec3(-1, -1, 0), glm::dvec3(1, -1, 0), glm::dvec3(1, 1, 0), glm::dvec3(-1, 1, 0)})
    g.positions.push_back(p);
  g.faces.push_back({q, q + 1, q + 2});
  g.faces.push_back({q, q + 2, q + 3});
  g.bbox_min = {-1, -1, 0};
  g.bbox_max = {1, 1, 0};  // the camera frames the quad; the grid is far outside

  Camera cam;
  cam.eye = {0, 0, 2};
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.orthographic = true;
  cam.ortho_height = 1.0;
  cam.width = cam.height = 16;
  cam.near_plane = 1.0;
  cam.far_plane = 3.0;
  GlIdRasterizer r(g);
  const IdImage img = r.render(cam, {}, 1.0);
  const uint32_t first = uint32_t(g.faces.size()) - 1;  // ID of the quad's first triangle
  ASSERT_GT(first, 1u << 24);
  std::set<uint32_t> seen(img.ids.begin(), img.ids.end());
  EXPECT_EQ(seen, (std::set<uint32_t>{first, first + 1}));
}

// An image larger than a tile is drawn tile by tile, every pixel exactly as one pass draws
// it: the triceratops with its features at 300×200 through 64 px tiles (and tiles of sizes
// that do not divide the image) equals the image drawn in one pass.
TEST(id_image, tiles_draw_every_pixel_as_one_pass) {
  const std::unique_ptr<MeshGeometry> tri = sample_geometry("triceratops");
  if (!tri) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const MeshGeometry& g = *tri;
  const Camera cam = look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 300, 200);
  const DetectedEdges d = detect_edges(g, cam);
  const IdImage whole = GlIdRasterizer(g).render(cam, d.features, 1.0);
  for (int side : {64, 77, 199}) {
    const IdImage tiled = GlIdRasterizer(g, side).render(cam, d.features, 1.0);
    ASSERT_EQ(tiled.width, whole.width);
    ASSERT_EQ(tiled.height, whole.height);
    EXPECT_TRUE(tiled.ids == whole.ids) << "tiles of " << side << " px";
  }
}
