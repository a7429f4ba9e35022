// Randomized silhouette detection (hybrid paper §2, after Markosian et al.): from last
// frame's silhouettes, a seeded random share of the edges and the walk along the contour,
// it finds what the brute force finds, in the same order, on small meshes; on the sample
// turntables it finds at least 99 % of the silhouette's image-space length every frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "pipeline/prepare_scene.h"
#include "pipeline/sequence.h"
#include "scene/load_scene.h"
#include "scene/procedural_mesh.h"
#include "silhouette/detect_edges.h"
#include "support/scenes.h"

using namespace inkline;
using inkline::test::geometry_of;
using inkline::test::look_at;

namespace {

DetectOptions random_options(double fraction = DetectOptions{}.random_fraction) {
  DetectOptions opt;
  opt.method = DetectMethod::Random;
  opt.random_fraction = fraction;
  return opt;
}

// The eye turned by deg about z through the origin.
glm::dvec3 turned(glm::dvec3 eye, double deg) {
  return glm::dvec3(glm::rotate(glm::dmat4(1.0), glm::radians(deg), glm::dvec3(0, 0, 1)) * glm::dvec4(eye, 1.0));
}

void expect_same(const DetectedEdges& got, const DetectedEdges& want) {
  ASSERT_EQ(got.features.size(), want.features.size());
  for (size_t i = 0; i < want.features.size(); ++i) {
    EXPECT_EQ(got.features[i].edge, want.features[i].edge) << i;
    EXPECT_EQ(got.features[i].kind, want.features[i].kind) << i;
  }
  EXPECT_EQ(got.silhouette_edges, want.silhouette_edges);
  EXPECT_EQ(got.silhouette, want.silhouette);
  EXPECT_EQ(got.border, want.border);
  EXPECT_EQ(got.crease, want.crease);
}

}  // namespace

// The brute force fills the new outputs too: every edge tested, the silhouette by index.
TEST(detect_random, brute_force_lists_its_silhouette_edges) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 64, 32)}});
  const DetectedEdges d = detect_edges(g, look_at(g, {2.5, -2.5, 1.8}));
  EXPECT_EQ(d.edges_tested, g.n_edges());
  EXPECT_EQ(d.silhouette_edges.size(), d.silhouette);
  EXPECT_TRUE(std::is_sorted(d.silhouette_edges.begin(), d.silhouette_edges.end()));
  for (uint32_t e : d.silhouette_edges) {
    const MeshEdge& edge = g.edges[e];
    EXPECT_NE(edge.f1, MeshEdge::kNoFace);
  }
}

// With last frame's silhouette (2° before), the random method finds exactly the brute
// force's edges, kinds and order, testing fewer edges; perspective and orthographic.
TEST(detect_random, finds_the_brute_force_set_on_a_sphere) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 64, 32)}});
  for (bool ortho : {false, true}) {
    Camera before = look_at(g, {2.5, -2.5, 1.8}), now = look_at(g, turned({2.5, -2.5, 1.8}, 2.0));
    before.orthographic = now.orthographic = ortho;
    const DetectedEdges previous = detect_edges(g, before);
    ASSERT_GT(previous.silhouette, 50u);
    for (double fraction : {0.0, 0.05, 1.0}) {
      const DetectedEdges got = detect_edges(g, now, random_options(fraction), previous.silhouette_edges, 7);
      expect_same(got, detect_edges(g, now));
      EXPECT_LT(got.edges_tested, g.n_edges()) << fraction;
      EXPECT_GT(got.edges_tested, previous.silhouette) << fraction;
    }
  }
}

// The same seed gives the same edges tested and the same result; the seed of a frame is a
// function of its number.
TEST(detect_random, seeded_and_deterministic) {
  const MeshGeometry g = geometry_of({{make_torus(0.35, 0.15, 64, 32)}});
  const Camera before = look_at(g, {2.5, -2.5, 1.8}), now = look_at(g, turned({2.5, -2.5, 1.8}, 3.0));
  const std::vector<uint32_t> previous = detect_edges(g, before).silhouette_edges;
  const DetectedEdges a = detect_edges(g, now, random_options(0.1), previous, detect_seed(12));
  const DetectedEdges b = detect_edges(g, now, random_options(0.1), previous, detect_seed(12));
  expect_same(a, b);
  EXPECT_EQ(a.edges_tested, b.edges_tested);
  EXPECT_EQ(detect_seed(12), detect_seed(12));
  EXPECT_NE(detect_seed(12), detect_seed(13));
  // Another seed draws other edges (so tests another number of them), with the same result.
  const DetectedEdges c = detect_edges(g, now, random_options(0.1), previous, detect_seed(13));
  expect_same(c, a);
  EXPECT_NE(c.edges_tested, a.edges_tested);
}

// Previous edges that are silhouettes no longer, or not edges at all, are tested and
// dropped; one edge still on the loop is enough to find all of it, with no random draws.
TEST(detect_random, stale_previous_edges) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 64, 32)}});
  const Camera now = look_at(g, {2.5, -2.5, 1.8});
  const DetectedEdges want = detect_edges(g, now);
  std::vector<uint32_t> previous = detect_edges(g, look_at(g, {-2.5, 2.5, -1.8})).silhouette_edges;
  std::vector<uint32_t> stale;  // of the opposite view: none is a silhouette now
  for (uint32_t e : previous)
    if (!std::binary_search(want.silhouette_edges.begin(), want.silhouette_edges.end(), e)) stale.push_back(e);
  ASSERT_GT(stale.size(), 10u);
  stale.push_back(uint32_t(g.n_edges()));  // past the edges: ignored
  stale.push_back(0xffffffffu);
  const DetectedEdges lost = detect_edges(g, now, random_options(0.0), stale, 1);
  EXPECT_EQ(lost.silhouette, 0u);  // nothing leads to the loop
  EXPECT_TRUE(lost.silhouette_edges.empty());
  std::vector<uint32_t> one = stale;
  one.push_back(want.silhouette_edges[want.silhouette_edges.size() / 2]);
  const DetectedEdges got = detect_edges(g, now, random_options(0.0), one, 1);
  expect_same(got, want);
}

// No previous silhouette (a still, a first frame): the brute force, every edge tested.
TEST(detect_random, empty_previous_is_the_brute_force) {
  const MeshGeometry g = geometry_of({{make_torus(0.35, 0.15, 64, 32)}});
  const Camera cam = look_at(g, {2.5, -2.5, 1.8});
  const DetectedEdges got = detect_edges(g, cam, random_options(0.0), {}, 3);
  expect_same(got, detect_edges(g, cam));
  EXPECT_EQ(got.edges_tested, g.n_edges());
}

// Borders and creases do not depend on the walk: all of them, as the brute force finds
// them, even with no random draws and a silhouette that is missed; with the kinds selected.
TEST(detect_random, borders_and_creases_are_the_brute_forces) {
  const MeshGeometry g = geometry_of({{make_plane(1.0, 6)},
                                      {make_cube(1.0), 0.6, {1.5, 0, 0}},
                                      {make_uv_sphere(0.4, 32, 16), 1.0, {0, 1.5, 0}}});
  const Camera before = look_at(g, {3.5, -3.0, 2.4}), now = look_at(g, turned({3.5, -3.0, 2.4}, 2.0));
  const std::vector<uint32_t> previous = detect_edges(g, before).silhouette_edges;
  for (double angle : {30.0, 60.0, 89.0, 91.0, 180.0})
    for (EdgeKind kinds : {EdgeKind::All, EdgeKind::Border | EdgeKind::Crease, EdgeKind::Crease}) {
      DetectOptions brute;
      brute.crease_angle_deg = angle;
      brute.kinds = kinds;
      DetectOptions opt = random_options(0.0);
      opt.crease_angle_deg = angle;
      opt.kinds = kinds;
      const DetectedEdges want = detect_edges(g, now, brute);
      expect_same(detect_edges(g, now, opt, previous, 5), want);
      // Started from one silhouette edge of the sphere only: the cube's outline is missed
      // unless its 90° edges are crease candidates (tested every frame), its borders and
      // creases never are.
      const std::vector<uint32_t> one = {previous.back()};
      const DetectedEdges part = detect_edges(g, now, opt, one, 5);
      EXPECT_EQ(part.border, want.border);
      EXPECT_EQ(part.crease, want.crease) << angle;
      if (angle < 90.0) {
        EXPECT_EQ(part.silhouette, want.silhouette) << angle;
      } else {
        EXPECT_LT(part.silhouette, want.silhouette) << angle;
      }
      for (const FeatureEdge& f : want.features) {
        if (f.kind == EdgeKind::Silhouette) continue;
        EXPECT_TRUE(std::any_of(part.features.begin(), part.features.end(),
                                [&](const FeatureEdge& p) { return p.edge == f.edge && p.kind == f.kind; }));
      }
    }
  EXPECT_EQ(detect_edges(g, now).border, 24u);  // the plane's sides
}

// Geometry without its edge index (built by hand) gets one for the call.
TEST(detect_random, geometry_without_an_edge_index) {
  MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 48, 24)}});
  const Camera before = look_at(g, {2.5, -2.5, 1.8}), now = look_at(g, turned({2.5, -2.5, 1.8}, 2.0));
  const std::vector<uint32_t> previous = detect_edges(g, before).silhouette_edges;
  const DetectedEdges with = detect_edges(g, now, random_options(0.05), previous, 9);
  g.edge_index = {};
  const DetectedEdges without = detect_edges(g, now, random_options(0.05), previous, 9);
  expect_same(without, with);
  EXPECT_EQ(without.edges_tested, with.edges_tested);
}

// The image-space length of a cube's top square seen from straight above, orthographic.
TEST(detect_random, image_length_of_the_silhouette) {
  const MeshGeometry g = geometry_of({{make_cube(1.0)}});
  Camera cam = look_at(g, {0.0, 0.0, 3.0});
  cam.up = {0.0, 1.0, 0.0};
  cam.orthographic = true;
  cam.ortho_height = 2.0;
  const DetectedEdges d = detect_edges(g, cam);
  ASSERT_EQ(d.silhouette_edges.size(), 4u);
  EXPECT_NEAR(image_length_px(g, cam, d.silhouette_edges), 4 * 512 / 2.0, 1e-9);  // 256 px a side
  EXPECT_EQ(image_length_px(g, cam, {}), 0.0);
  EXPECT_EQ(image_length_px(g, cam, {uint32_t(g.n_edges())}), 0.0);
}

// The sample turntables turning 2° a frame for 20 frames, as the command line frames them:
// after the first frame (the brute force), the default random share finds at least 99 % of
// the brute force's silhouette length every frame, testing fewer edges; borders, creases
// and the order of the features stay the brute force's.
class RandomTurntable : public ::testing::TestWithParam<const char*> {};

TEST_P(RandomTurntable, finds_99_percent_of_the_silhouette_every_frame) {
  const std::string dir = std::string(INKLINE_SOURCE_DIR) + "/samples/";
  const std::string name = GetParam();
  if (!std::filesystem::exists(dir + "meshes/" + name + ".off"))
    GTEST_SKIP() << "samples/meshes/" << name << ".off missing: run samples/fetch-meshes.sh";
  Scene s = load_scene(dir + name + ".xml");
  s.animation.turntable_deg = 40.0;
  s.has_render_frames = true;
  s.render_frames = {1, 20};
  const PreparedScene prepared = prepare_scene(s);
  const MeshGeometry& g = prepared.geometry;
  Sequence seq(s, prepared, FrameOptions{}, plan_sequence(s));
  const DetectOptions opt = random_options();
  std::vector<uint32_t> previous;
  double least = 1.0;
  for (int k = 1; k <= 20; ++k) {
    const Camera cam = seq.camera_at(k);
    const DetectedEdges got = detect_edges(g, cam, opt, previous, detect_seed(k));
    const DetectedEdges all = detect_edges(g, cam);
    const double share = image_length_px(g, cam, got.silhouette_edges) / image_length_px(g, cam, all.silhouette_edges);
    EXPECT_GE(share, 0.99) << name << " frame " << k;
    least = std::min(least, share);
    if (k == 1) {
      EXPECT_EQ(got.edges_tested, g.n_edges());
      EXPECT_EQ(share, 1.0);
    } else {
      EXPECT_LT(got.edges_tested, g.n_edges() / 2) << k;
    }
    EXPECT_EQ(got.border, all.border);
    EXPECT_EQ(got.crease, all.crease);
    EXPECT_LE(got.silhouette, all.silhouette);
    EXPECT_TRUE(std::is_sorted(got.features.begin(), got.features.end(),
                               [](const FeatureEdge& a, const FeatureEdge& b) { return a.edge < b.edge; }));
    for (uint32_t e : got.silhouette_edges)  // every edge found is a silhouette edge
      EXPECT_TRUE(std::binary_search(all.silhouette_edges.begin(), all.silhouette_edges.end(), e));
    previous = got.silhouette_edges;
  }
  RecordProperty("least_found_share", std::to_string(least));
}

INSTANTIATE_TEST_SUITE_P(samples, RandomTurntable, ::testing::Values("triceratops", "armadillo"));
