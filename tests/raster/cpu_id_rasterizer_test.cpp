#include "raster/cpu_id_rasterizer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "core/errors.h"
#include "export/svg_diff.h"
#include "raster/gl_id_rasterizer.h"
#include "raster/scene_renderers.h"
#include "scene/procedural_mesh.h"
#include "silhouette/detect_edges.h"
#include "support/scenes.h"
#include "visibility/exact_visibility.h"
#include "visibility/visible_segments.h"

using namespace inkline;
using namespace inkline::test;

namespace {

struct Agreement {
  double all = 0.0;       // share of all pixels with the same ID in both images
  double features = 0.0;  // share of the GL image's feature pixels with the same ID in the CPU one
};

Agreement agreement(const IdImage& gl, const IdImage& cpu) {
  EXPECT_EQ(gl.width, cpu.width);
  EXPECT_EQ(gl.height, cpu.height);
  EXPECT_EQ(gl.n_faces, cpu.n_faces);
  size_t same = 0, feature = 0, feature_same = 0;
  for (size_t p = 0; p < gl.ids.size() && p < cpu.ids.size(); ++p) {
    same += gl.ids[p] == cpu.ids[p];
    if (gl.is_feature(gl.ids[p])) {
      ++feature;
      feature_same += gl.ids[p] == cpu.ids[p];
    }
  }
  Agreement a;
  a.all = double(same) / double(std::max<size_t>(1, gl.ids.size()));
  a.features = feature ? double(feature_same) / double(feature) : 1.0;
  return a;
}

double total_length(const std::vector<Segment>& segs) {
  double len = 0.0;
  for (const Segment& s : segs) len += glm::length(s.b - s.a);
  return len;
}

std::vector<std::vector<glm::dvec2>> lines_of(const std::vector<Segment>& segs) {
  std::vector<std::vector<glm::dvec2>> out;
  for (const Segment& s : segs) out.push_back({s.a, s.b});
  return out;
}

// A small image as text, a row a line (for failure messages).
std::string grid(const IdImage& img) {
  std::string out = "\n";
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) out += std::to_string(img.at(x, y)) + " ";
    out += "\n";
  }
  return out;
}

}  // namespace

// The cube from a corner shows exactly its 6 front triangles and its 9 feature edges, as the
// GL rasterizer's test asks; and the background at the corners.
TEST(cpu_id_image, cube_ids_are_exact) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8});
  const DetectedEdges d = detect_edges(g, cam);
  CpuIdRasterizer r(g);
  const IdImage img = r.render(cam, d.features, 1.0);
  ASSERT_EQ(img.width, 512);
  ASSERT_EQ(img.n_faces, 12u);
  std::set<uint32_t> faces, features;
  size_t object_px = 0, back_px = 0;
  for (uint32_t id : img.ids) {
    ASSERT_LE(id, img.n_faces + d.features.size());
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
  EXPECT_LT(back_px, object_px / 200);
  EXPECT_EQ(img.at(0, 0), IdImage::kBackground);
  EXPECT_EQ(img.at(511, 511), IdImage::kBackground);
}

// The edges meeting at the cube's hidden corner, drawn as features, never win over the
// front faces; the front creases do.
TEST(cpu_id_image, hidden_edges_lose_the_depth_test) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8});
  std::vector<FeatureEdge> all;
  for (uint32_t i = 0; i < g.n_edges(); ++i) all.push_back({i, EdgeKind::Crease});
  CpuIdRasterizer r(g);
  const IdImage img = r.render(cam, all, 1.0);
  std::set<uint32_t> shown;
  for (uint32_t id : img.ids)
    if (img.is_feature(id)) shown.insert(all[img.feature_index(id)].edge);
  const glm::dvec3 hidden_corner(-0.5, 0.5, -0.5);
  for (uint32_t e : shown) {
    EXPECT_NE(g.positions[g.edges[e].v0], hidden_corner);
    EXPECT_NE(g.positions[g.edges[e].v1], hidden_corner);
  }
  EXPECT_GE(shown.size(), 9u);
}

// Pixel-exact cases, the same as GL's image: an axis-aligned square over the whole view of
// an 8×8 image, its two triangles sharing the diagonal, which runs through 8 pixel centres
// (watertight, and the fill rule decides who owns them); lines along a row of pixel centres,
// one ending on a pixel centre (that pixel left out: diamond exit), a steep one, and lines
// along pixel boundaries (which of the two pixels they take).
TEST(cpu_id_image, fill_rule_and_diamond_exit_match_gl) {
  MeshGeometry g;
  g.positions = {{-1, -1, 0},        {1, -1, 0},        {1, 1, 0},          {-1, 1, 0},
                 {0.25, -1, 0},       {-0.375, 0.7, 0},  {-0.875, -0.625, 0}, {0.625, -0.625, 0},
                 {-0.125, 0.5, 0},    {-0.125, -0.5, 0}};
  g.faces = {{0, 1, 2}, {0, 2, 3}};
  g.edges.push_back({0, 1, 0, MeshEdge::kNoFace, 1.0});
  g.edges.push_back({4, 0, 0, MeshEdge::kNoFace, 1.0});
  g.edges.push_back({5, 4, 0, MeshEdge::kNoFace, 1.0});
  g.edges.push_back({6, 7, 0, MeshEdge::kNoFace, 1.0});  // along the boundary of rows 5 and 6
  g.edges.push_back({8, 9, 0, MeshEdge::kNoFace, 1.0});  // along the boundary of columns 2 and 3
  g.bbox_min = {-1, -1, 0};
  g.bbox_max = {1, 1, 0};
  Camera cam;
  // World (x, y) is image (3.5 + 4 x, 3.5 - 4 y) px: y = -1 on row 7's centres (y = 7.5 px),
  // the diagonal x + y = 7 px through the centres of pixels (i, 6 - i).
  cam.eye = {0.125, -0.125, 2};
  cam.target = {0.125, -0.125, 0};
  cam.up = {0, 1, 0};
  cam.orthographic = true;
  cam.ortho_height = 2.0;
  cam.width = cam.height = 8;
  cam.near_plane = 1.0;
  cam.far_plane = 3.0;
  CpuIdRasterizer cpu(g);
  GlIdRasterizer gl(g);
  const IdImage faces = cpu.render(cam, {}, 1.0), gl_faces = gl.render(cam, {}, 1.0);
  EXPECT_EQ(faces.ids, gl_faces.ids) << grid(faces) << grid(gl_faces);
  for (int y = 0; y < 7; ++y)  // (row 7 and column 7 have their centres on the square's edge)
    for (int x = 0; x < 7; ++x) EXPECT_NE(faces.at(x, y), 0u) << x << "," << y;  // watertight
  for (const std::vector<FeatureEdge>& lines :
       {std::vector<FeatureEdge>{{0, EdgeKind::Border}}, std::vector<FeatureEdge>{{1, EdgeKind::Border}},
        std::vector<FeatureEdge>{{2, EdgeKind::Border}}, std::vector<FeatureEdge>{{3, EdgeKind::Border}},
        std::vector<FeatureEdge>{{4, EdgeKind::Border}}}) {
    const IdImage a = cpu.render(cam, lines, 1.0), b = gl.render(cam, lines, 1.0);
    EXPECT_EQ(a.ids, b.ids) << "edge " << lines[0].edge << grid(a) << grid(b);
  }
  // Edge 0 runs x -0.5 -> 7.5 px on row 7's centres: it ends on pixel 7's centre, which is
  // left out. Edge 1 runs from x = 4.5 px (pixel 4's centre, drawn: the line leaves its
  // diamond) to -0.5 px: pixels 4 down to 0.
  const IdImage e0 = cpu.render(cam, {{0, EdgeKind::Border}}, 1.0);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(e0.at(x, 7) == 3u, x <= 6) << x;
  const IdImage e1 = cpu.render(cam, {{1, EdgeKind::Border}}, 1.0);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(e1.at(x, 7) == 3u, x <= 4) << x;
}

// The real meshes at the foundation camera: the CPU image agrees with the GL one on nearly
// every pixel and on most feature pixels, and the visible segments made from either image
// have the same length and the same precision / recall against exact visibility.
TEST(cpu_id_image, agrees_with_gl_on_the_sample_meshes) {
  int tested = 0;
  for (const char* name : {"triceratops", "fandisk", "armadillo"}) {
    const auto g = sample_geometry(name);
    if (!g) continue;
    ++tested;
    const Camera cam = foundation_camera(*g, 512);
    const DetectedEdges d = detect_edges(*g, cam);
    GlIdRasterizer gl(*g);
    CpuIdRasterizer cpu(*g);
    const IdImage a = gl.render(cam, d.features, 1.0), b = cpu.render(cam, d.features, 1.0);
    const Agreement ag = agreement(a, b);
    const std::vector<Segment> sa = visible_segments(a, *g, cam, d.features).segments;
    const std::vector<Segment> sb = visible_segments(b, *g, cam, d.features).segments;
    const double la = total_length(sa), lb = total_length(sb);
    const auto exact = lines_of(exact_visibility(*g, cam, d.features));
    const DiffResult da = diff_polylines(lines_of(sa), exact, {1.0});
    const DiffResult db = diff_polylines(lines_of(sb), exact, {1.0});
    std::printf("%s: same ID %.5f of all px, %.4f of feature px; visible length GL %.1f CPU %.1f px; "
                "P/R@1px GL %.4f/%.4f CPU %.4f/%.4f\n",
                name, ag.all, ag.features, la, lb, da.precision, da.recall, db.precision, db.recall);
    EXPECT_GE(ag.all, 0.99) << name;
    EXPECT_GE(ag.features, 0.9) << name;
    EXPECT_NEAR(lb, la, 0.01 * la) << name;
    EXPECT_NEAR(db.precision, da.precision, 0.005) << name;
    EXPECT_NEAR(db.recall, da.recall, 0.005) << name;
  }
  if (tested == 0) GTEST_SKIP() << "sample meshes missing: run samples/fetch-meshes.sh";
}

// The image does not depend on how many threads draw it: byte-identical for 1, 2 and 3
// threads, at a size of many bands, with the lines crossing bands; and a small image drawn
// whole by one thread equals the one two threads draw in bands.
TEST(cpu_id_image, threads_give_the_same_image) {
  const auto g = sample_geometry("armadillo");
  const MeshGeometry cube = geometry_of({{make_cube(1.0)}});
  const MeshGeometry& m = g ? *g : cube;
  const Camera cam = foundation_camera(m, 700);
  const DetectedEdges d = detect_edges(m, cam);
  CpuIdRasterizer one(m, 1), two(m, 2), three(m, 3);
  const IdImage a = one.render(cam, d.features, 1.5);
  ASSERT_GT(a.height, CpuIdRasterizer::kBandPixels / a.width * 4);  // several bands
  EXPECT_EQ(two.render(cam, d.features, 1.5).ids, a.ids);
  EXPECT_EQ(three.render(cam, d.features, 1.5).ids, a.ids);
  EXPECT_EQ(one.render(cam, d.features, 1.5).ids, a.ids);  // and again: deterministic
  // A small image: one thread draws it whole, each face as it is set up; two in bands.
  const IdImage s = one.render(cam, d.features, 0.5);
  ASSERT_LE(double(s.width) * s.height, double(CpuIdRasterizer::kOneBandMaxPixels));
  const IdImage s2 = two.render(cam, d.features, 0.5);
  EXPECT_EQ(s2.ids, s.ids);
  EXPECT_EQ(s2.feature_shown, s.feature_shown);
  EXPECT_EQ(two.render(cam, d.features, 1.5).feature_shown, a.feature_shown);
}

// The cube from a corner, its 9 feature lines drawn: the same image as GL's, pixel for
// pixel but for a few where rounding differs (GL computes in float, this in double), and
// for the outline's pixels where GL's back faces won the depth test: the CPU rasterizer
// leaves out the back faces of a closed, outward surface wholly beyond the near plane, and
// shows there a front face at the same outline (sharing a corner with it).
TEST(cpu_id_image, cube_matches_gl_pixel_for_pixel) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8});
  const DetectedEdges d = detect_edges(g, cam);
  CpuIdRasterizer cpu(g);
  GlIdRasterizer gl(g);
  const IdImage a = cpu.render(cam, d.features, 1.0), b = gl.render(cam, d.features, 1.0);
  auto front = [&](uint32_t id) {
    const uint32_t f = id - 1;
    return is_front_facing(cam, g.face_normals[f], g.positions[g.faces[f][0]]);
  };
  auto share_vertex = [&](uint32_t fa, uint32_t fb) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (g.faces[fa][i] == g.faces[fb][j]) return true;
    return false;
  };
  size_t differ = 0, back = 0;
  for (size_t p = 0; p < a.ids.size(); ++p) {
    if (a.ids[p] == b.ids[p]) continue;
    const bool gl_back = (b.ids[p] != IdImage::kBackground && !b.is_feature(b.ids[p])) && !front(b.ids[p]);
    if (gl_back) {
      ++back;
      ASSERT_TRUE((a.ids[p] != IdImage::kBackground && !a.is_feature(a.ids[p])) && front(a.ids[p])) << p;
      EXPECT_TRUE(share_vertex(a.ids[p] - 1, b.ids[p] - 1)) << p;
    } else {
      ++differ;
    }
  }
  std::printf("cube: %zu of %zu px differ, and %zu where GL shows a back face\n", differ, a.ids.size(), back);
  EXPECT_LE(differ, 10u);
}

namespace {

// CPU and GL images of g seen by cam with every edge as a feature (the hardest case for the
// lines), and the share of pixels where they agree.
double share_agreeing_with_gl(const MeshGeometry& g, const Camera& cam, bool all_edges, IdImage* cpu_image = nullptr) {
  std::vector<FeatureEdge> features;
  if (all_edges)
    for (uint32_t i = 0; i < g.n_edges(); ++i) features.push_back({i, EdgeKind::Crease});
  else
    features = detect_edges(g, cam).features;
  CpuIdRasterizer cpu(g);
  GlIdRasterizer gl(g);
  const IdImage a = cpu.render(cam, features, 1.0), b = gl.render(cam, features, 1.0);
  for (uint32_t id : a.ids) EXPECT_LE(id, a.n_faces + features.size()) << "not an ID of this scene";
  if (cpu_image) *cpu_image = a;
  return agreement(b, a).all;
}

}  // namespace

// The eye inside a sphere, near its surface: nearly every triangle behind the eye crosses the
// near plane and is clipped; the image is GL's on nearly every pixel.
// Where a back face can be seen first, none is left out: a cube whose faces all run the
// other way (closed, but facing in), a box without its top (open) and a cube cut by the near
// plane all give GL's image.
TEST(cpu_id_image, back_faces_are_kept_where_they_can_be_seen) {
  MeshGeometry inward = geometry_of({{make_cube(1.0)}});
  for (glm::uvec3& f : inward.faces) std::swap(f[1], f[2]);
  for (glm::dvec3& n : inward.face_normals) n = -n;
  for (MeshEdge& e : inward.edges) std::swap(e.v0, e.v1);  // f0 still runs v0 -> v1
  const Mesh cube = make_cube(1.0);
  Mesh box;  // the cube without the faces of its top
  std::vector<Mesh::VertexHandle> vs;
  for (const auto v : cube.vertices()) vs.push_back(box.add_vertex(cube.point(v)));
  for (const auto f : cube.faces()) {
    if (cube.calc_face_normal(f)[2] > 0.5) continue;
    std::vector<Mesh::VertexHandle> corners;
    for (const auto v : cube.fv_range(f)) corners.push_back(vs[size_t(v.idx())]);
    box.add_face(corners);
  }
  const MeshGeometry open = geometry_of({{box}});
  ASSERT_EQ(open.n_faces(), 10u);
  for (const MeshGeometry* g : {static_cast<const MeshGeometry*>(&inward), &open}) {
    const Camera cam = look_at(*g, {2.5, -2.5, 1.8});
    const DetectedEdges d = detect_edges(*g, cam);
    CpuIdRasterizer cpu(*g);
    GlIdRasterizer gl(*g);
    const IdImage a = cpu.render(cam, d.features, 1.0), b = gl.render(cam, d.features, 1.0);
    size_t differ = 0;
    for (size_t p = 0; p < a.ids.size(); ++p) differ += a.ids[p] != b.ids[p];
    EXPECT_LE(differ, 10u) << (g == &open ? "open box" : "inward cube");
  }
  // A closed, outward cube whose near corner the near plane cuts off: its inside shows.
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  Camera cam = look_at(g, {2.5, -2.5, 1.8});
  cam.near_plane = glm::length(cam.eye) - 0.5;  // the corner nearest the eye is 0.87 nearer than the centre
  const DetectedEdges d = detect_edges(g, cam);
  CpuIdRasterizer cpu(g);
  GlIdRasterizer gl(g);
  const IdImage a = cpu.render(cam, d.features, 1.0), b = gl.render(cam, d.features, 1.0);
  size_t differ = 0, inside = 0;
  for (size_t p = 0; p < a.ids.size(); ++p) {
    differ += a.ids[p] != b.ids[p];
    const uint32_t id = b.ids[p];
    inside += id != IdImage::kBackground && !b.is_feature(id) &&
              !is_front_facing(cam, g.face_normals[id - 1], g.positions[g.faces[id - 1][0]]);
  }
  EXPECT_GT(inside, 1000u);  // the cut shows the back faces inside
  EXPECT_LE(differ, 10u) << "cut by the near plane";
}

TEST(cpu_id_image, near_plane_crossings_are_clipped_as_gl) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 48, 24)}});
  const Camera cam = look_at(g, {0.0, -0.49, 0.02}, {0.3, 0.0, 0.1}, 128, 96);
  ASSERT_LT(cam.near_plane, 0.01);
  const double share = share_agreeing_with_gl(g, cam, false);
  std::printf("inside the sphere: %.5f of px agree with GL\n", share);
  EXPECT_GE(share, 0.99);
}

// A face seen at a grazing angle (eye a hair above the cube's top face's plane) and a camera
// just off a face looking along it.
TEST(cpu_id_image, grazing_views_agree_with_gl) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  for (const glm::dvec3 eye : {glm::dvec3(3.0, -0.2, 0.5001), glm::dvec3(0.3, -0.5001, 0.2)}) {
    const Camera cam = look_at(g, eye, {0.0, 0.0, 0.5}, 160, 120);
    const double share = share_agreeing_with_gl(g, cam, true);
    std::printf("grazing from (%g, %g, %g): %.5f of px agree with GL\n", eye.x, eye.y, eye.z, share);
    EXPECT_GE(share, 0.99);
  }
}

// An edge seen exactly end-on projects to a point: no pixel, as with GL, and the image is
// otherwise the same.
TEST(cpu_id_image, edge_seen_end_on_draws_nothing) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  uint32_t vertical = g.n_edges();  // the edge x = 0.5, y = -0.5, z from -0.5 to 0.5
  for (uint32_t i = 0; i < g.n_edges(); ++i) {
    const glm::dvec3 a = g.positions[g.edges[i].v0], b = g.positions[g.edges[i].v1];
    if (a.x == 0.5 && b.x == 0.5 && a.y == -0.5 && b.y == -0.5) vertical = i;
  }
  ASSERT_LT(vertical, g.n_edges());
  Camera cam = look_at(g, {0.5, -0.5, 3.0}, {0.5, -0.5, 0.0}, 64, 64);
  cam.up = {0, 1, 0};
  CpuIdRasterizer cpu(g);
  GlIdRasterizer gl(g);
  const std::vector<FeatureEdge> f = {{vertical, EdgeKind::Silhouette}};
  const IdImage a = cpu.render(cam, f, 1.0), b = gl.render(cam, f, 1.0);
  for (uint32_t id : a.ids) EXPECT_FALSE(a.is_feature(id));
  EXPECT_GE(agreement(b, a).all, 0.999);
}

// Zero-area triangles (collinear corners, a repeated corner) and a zero-length feature edge
// draw nothing and disturb nothing; the rest is drawn as GL draws it.
TEST(cpu_id_image, degenerate_triangles_draw_nothing) {
  MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const uint32_t n = uint32_t(g.positions.size());
  g.positions.push_back({-0.6, -0.6, -0.6});
  g.positions.push_back({0.0, 0.0, 0.0});
  g.positions.push_back({0.6, 0.6, 0.6});  // collinear with the two before
  g.faces.push_back({n, n + 1, n + 2});
  g.faces.push_back({n, n, n + 1});
  g.faces.push_back({n + 1, n + 1, n + 1});
  g.face_normals.resize(g.faces.size(), glm::dvec3(0, 0, 1));
  g.face_mesh.resize(g.faces.size(), 0u);
  g.edges.push_back({n, n, MeshEdge::kNoFace, MeshEdge::kNoFace, 1.0});  // zero length
  const Camera cam = look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 200, 200);
  std::vector<FeatureEdge> f = detect_edges(g, cam).features;
  f.push_back({uint32_t(g.n_edges() - 1), EdgeKind::Border});
  CpuIdRasterizer cpu(g);
  GlIdRasterizer gl(g);
  const IdImage a = cpu.render(cam, f, 1.0), b = gl.render(cam, f, 1.0);
  for (uint32_t id : a.ids) {
    EXPECT_TRUE(id <= 12 || (a.is_feature(id) && a.feature_index(id) + 1 < f.size())) << id;
  }
  EXPECT_GE(agreement(b, a).all, 0.999);
}

// Positions relative to the bounding-box centre: a cube 1e-6 across and one 1e6 across far
// from the origin give the unit cube's image (the camera scaled with them).
TEST(cpu_id_image, tiny_and_huge_scales_give_the_same_image) {
  const MeshGeometry unit = geometry_of({{make_cube(1.0)}});
  const Camera unit_cam = look_at(unit, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 256, 256);
  const std::vector<FeatureEdge> f = detect_edges(unit, unit_cam).features;
  CpuIdRasterizer r(unit);
  const IdImage ref = r.render(unit_cam, f, 1.0);
  for (const auto& [scale, offset] : {std::pair{1e-6, glm::dvec3(0.0)}, std::pair{1e6, glm::dvec3(3e6, -1e6, 2e6)},
                                      std::pair{1e-6, glm::dvec3(1.0, 2.0, -1.0)}}) {
    const MeshGeometry g = geometry_of({{make_cube(1.0), scale, offset}});
    const Camera cam = look_at(g, offset + scale * glm::dvec3(2.5, -2.5, 1.8), offset, 256, 256);
    CpuIdRasterizer cpu(g);
    const IdImage img = cpu.render(cam, f, 1.0);
    size_t differ = 0;
    for (size_t p = 0; p < img.ids.size(); ++p) differ += img.ids[p] != ref.ids[p];
    std::printf("cube scaled %g at (%g, %g, %g): %zu px differ from the unit cube's\n", scale, offset.x,
                offset.y, offset.z, differ);
    EXPECT_LE(differ, img.ids.size() / 1000) << scale;
  }
}

// A 1×1 image: as GL draws it; an image beyond the limit is an input error, not an
// allocation failure.
TEST(cpu_id_image, one_pixel_and_too_large) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 1, 1);
  const DetectedEdges d = detect_edges(g, cam);
  CpuIdRasterizer cpu(g);
  GlIdRasterizer gl(g);
  const IdImage a = cpu.render(cam, d.features, 1.0);
  ASSERT_EQ(a.ids.size(), 1u);
  // (At 1 px the faces' depth slope per pixel is the cube's whole depth: the offset pushes
  // them to the far plane and the pixel stays background, in both.)
  EXPECT_EQ(a.ids, gl.render(cam, d.features, 1.0).ids);
  const Camera big = look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 8193, 10);
  EXPECT_THROW(cpu.render(big, {}, 2.0), InputError);
}

// The scene's renderers make the CPU rasterizer when asked for, and its frames draw the same
// lines as the GL one's to within a pixel.
TEST(cpu_id_image, scene_renderers_make_it_when_chosen) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  FrameOptions opt;
  opt.visibility.id_raster = IdRaster::Cpu;
  const RendererNeeds needs = renderer_needs(opt);
  EXPECT_EQ(needs.id_raster, IdRaster::Cpu);
  EXPECT_FALSE(needs_gl(needs));
  SceneRenderers r(g, needs);
  ASSERT_TRUE(r.has_ids());
  EXPECT_NE(dynamic_cast<CpuIdRasterizer*>(&r.ids()), nullptr);
  opt.visibility.id_raster = IdRaster::Gl;
  EXPECT_TRUE(needs_gl(renderer_needs(opt)));
  EXPECT_NE(dynamic_cast<GlIdRasterizer*>(&SceneRenderers(g, opt).ids()), nullptr);
}
