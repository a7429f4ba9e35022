// A deforming mesh through the pipeline: the scene's shape at each frame's time, the same
// faces at new positions, the camera's depth range holding it at every frame, and the
// sample samples/waves.xml rendered as a sequence whose geometry and lines move.
#include "pipeline/scene_shape.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "pipeline/sequence.h"
#include "scene/load_scene.h"
#include "scene/resolve_styles.h"
#include "scene/wave_surface.h"

using namespace inkline;

namespace {

// samples/waves.xml, made smaller so that its frames render fast.
Scene waves_sample() {
  Scene s = load_scene(std::string(INKLINE_SOURCE_DIR) + "/samples/waves.xml");
  s.camera.width = 240;
  s.camera.height = 150;
  return s;
}

std::vector<glm::dvec2> segment_ends(const FrameResult& r) {
  std::vector<glm::dvec2> v;
  for (const Segment& sg : r.segments) v.push_back(sg.a), v.push_back(sg.b);
  return v;
}

}  // namespace

TEST(scene_shape, frame_time_starts_at_the_timeline) {
  EXPECT_EQ(frame_time({1, 24}, 12.0, 1), 0.0);
  EXPECT_DOUBLE_EQ(frame_time({1, 24}, 12.0, 7), 0.5);
  EXPECT_DOUBLE_EQ(frame_time({10, 20}, 24.0, 22), 0.5);
}

// The sample's wave is made at t = 0 when the scene is prepared (a still draws that), and
// re-made at other times with the same faces and edges, only positions and what follows
// from them changing.
TEST(scene_shape, the_wave_keeps_its_faces_and_moves_its_vertices) {
  Scene s = waves_sample();
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.meshes[0].procedural, "wave");
  // The edge index is made only for the randomized silhouette search, and kept sorted.
  EXPECT_FALSE(has_edge_index(prepare_scene(s).geometry));
  s.frame.detect.method = DetectMethod::Random;
  const PreparedScene p = prepare_scene(s);
  ASSERT_TRUE(has_edge_index(p.geometry));
  ASSERT_EQ(p.deforming.size(), 1u);
  const WaveOptions& o = p.deforming[0].wave;
  EXPECT_EQ(p.geometry.n_faces(), size_t(2 * o.cells * o.cells));
  EXPECT_EQ(p.faces_in_files, p.geometry.n_faces());
  EXPECT_EQ(p.geometry.positions, wave_positions(o, 0.0));  // no fit, no transform
  EXPECT_EQ(shape_at(p, 0.0).positions, p.geometry.positions);

  const MeshGeometry a = shape_at(p, 1.0 / 12), b = shape_at(p, 2.0 / 12);
  for (const MeshGeometry* g : {&a, &b}) {
    EXPECT_EQ(g->faces, p.geometry.faces);
    EXPECT_EQ(g->face_mesh, p.geometry.face_mesh);
    ASSERT_EQ(g->edges.size(), p.geometry.edges.size());
    for (size_t e = 0; e < g->edges.size(); ++e) {
      EXPECT_EQ(g->edges[e].v0, p.geometry.edges[e].v0);
      EXPECT_EQ(g->edges[e].v1, p.geometry.edges[e].v1);
      EXPECT_EQ(g->edges[e].f0, p.geometry.edges[e].f0);
      EXPECT_EQ(g->edges[e].f1, p.geometry.edges[e].f1);
    }
    EXPECT_EQ(g->edge_index.vertex_edges, p.geometry.edge_index.vertex_edges);
    for (const glm::dvec3& n : g->face_normals) ASSERT_GT(n.z, 0.0);
  }
  EXPECT_NE(a.positions, p.geometry.positions);
  EXPECT_NE(a.positions, b.positions);
  EXPECT_NE(a.face_normals, b.face_normals);
  EXPECT_NE(a.edge_index.by_sharpness, b.edge_index.by_sharpness);  // sorted again
}

// Fitted and placed, the wave is re-made through the same transform, and the spheres the
// sequence's depth range comes from hold it at every time.
TEST(scene_shape, a_placed_wave_stays_inside_its_sphere) {
  Scene s = waves_sample();
  s.meshes[0].fit = true;
  s.meshes[0].transform = glm::dmat4(2.0);  // doubled
  s.meshes[0].transform[3] = glm::dvec4(0.5, 0.0, 0.25, 1.0);
  s.meshes[0].wave.cells = 32;
  const PreparedScene p = prepare_scene(s);
  const std::vector<animate::Sphere> spheres = spheres_over_time(p, 1);
  ASSERT_EQ(spheres.size(), 1u);
  EXPECT_NEAR(p.geometry.bbox_max.x - p.geometry.bbox_min.x, 2.0, 1e-9);  // fitted: side 1, doubled
  for (int k = 1; k <= 24; ++k) {
    const MeshGeometry g = shape_at(p, frame_time({1, 24}, 12.0, k));
    for (const glm::dvec3& v : g.positions)
      ASSERT_LE(glm::length(v - spheres[0].centre), spheres[0].radius * (1 + 1e-12)) << k;
    EXPECT_NEAR(g.bbox_max.x, p.geometry.bbox_max.x, 1e-12);  // x and y stay
  }
}

// The sample as a sequence: every frame's geometry differs from the one before, the lines
// move with it, and a frame rendered after others is the frame rendered alone (the renderers
// were moved to each frame's positions, not left at rest).
TEST(scene_shape, the_waves_sample_renders_frames_that_move) {
  const Scene s = waves_sample();
  ASSERT_TRUE(is_sequence(s));
  const SequencePlan plan = plan_sequence(s);
  EXPECT_EQ(plan.frames.count(), 24);
  const FrameOptions opt = frame_options(s);
  EXPECT_TRUE(opt.hatch.enabled);
  const PreparedScene prepared = prepare_scene(s);
  Sequence seq(s, prepared, opt, plan);
  EXPECT_DOUBLE_EQ(seq.time_of(13), 1.0);
  EXPECT_EQ(seq.geometry_at(1).positions, prepared.geometry.positions);
  for (int k = 2; k <= 24; ++k) EXPECT_NE(seq.geometry_at(k).positions, seq.geometry_at(k - 1).positions) << k;

  SceneRenderers renderers(prepared.geometry, opt);
  std::vector<FrameResult> frames;
  for (int k = 1; k <= 3; ++k) frames.push_back(seq.render(k, renderers));
  for (size_t i = 0; i < frames.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(frames[i].stats.get_count("faces"), double(prepared.geometry.n_faces()));
    EXPECT_GT(frames[i].stats.get_count("silhouette_edges"), 0.0);  // crests turned away
    const Layer* hatching = frames[i].frame.find(LayerKind::Hatching);
    ASSERT_NE(hatching, nullptr);
    EXPECT_FALSE(hatching->strokes.empty());
    if (i > 0) {
      EXPECT_NE(segment_ends(frames[i]), segment_ends(frames[i - 1]));
    }
  }
  Sequence fresh(s, prepared, opt, plan);
  SceneRenderers fresh_renderers(prepared.geometry, opt);
  EXPECT_EQ(segment_ends(fresh.render(3, fresh_renderers)), segment_ends(frames[2]));
  EXPECT_GE(frames[1].stats.get_ms("pose"), 0.0);
}

// What a frame of the sample spends on its shape: re-making the wave's 97² vertices, its
// normals, cosines, the sharpness order and the box (printed; the bound is loose).
TEST(scene_shape, the_samples_shape_is_cheap_to_remake) {
  const PreparedScene p = prepare_scene(waves_sample());
  double best = 1e9;
  for (int k = 1; k <= 12; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const MeshGeometry g = shape_at(p, k / 12.0);
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_EQ(g.n_faces(), p.geometry.n_faces());
  }
  std::cout << "    shape_at, samples/waves.xml (96 x 96 cells): " << best << " ms\n";
  EXPECT_LT(best, 50.0);
}
