// The sequence driver: the timeline and the frames rendered, a turntable that does not zoom,
// frames that are a function of their number alone, and the state they hand on.
#include "pipeline/sequence.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "core/errors.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;

namespace {

// A bare-mesh scene of the triceratops (fitted, framed automatically), or none.
std::optional<Scene> triceratops_scene() {
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(file)) return std::nullopt;
  Scene s;
  s.source = file;
  s.meshes.push_back(fitted_mesh(file));
  return s;
}

}  // namespace

TEST(sequence_plan, timeline_and_frames) {
  Scene s;
  s.source = "x.off";
  EXPECT_FALSE(is_sequence(s));
  s.animation.turntable_deg = 90;
  EXPECT_TRUE(is_sequence(s));
  EXPECT_THROW(plan_sequence(s), InputError);  // moves, but no frames
  s.has_render_frames = true;
  s.render_frames = {3, 9};
  SequencePlan p = plan_sequence(s);
  EXPECT_EQ(p.timeline.first, 3);  // --frames is the timeline without <animation frames>
  EXPECT_EQ(p.frames.last, 9);
  s.animation.has_frames = true;
  s.animation.frames = {1, 120};
  p = plan_sequence(s);
  EXPECT_EQ(p.timeline.last, 120);  // --frames picks frames of the animation's timeline
  EXPECT_EQ(p.frames.first, 3);
  s.render_frames = {100, 130};
  EXPECT_THROW(plan_sequence(s), InputError);  // outside it
}

// An automatic camera frames the sphere that holds the meshes at every frame, and a
// turntable of the whole scene turns the camera about it: the distance never changes.
TEST(sequence, a_turntable_does_not_zoom) {
  std::optional<Scene> s = triceratops_scene();
  if (!s) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  s->animation.turntable_deg = 360;
  s->has_render_frames = true;
  s->render_frames = {1, 24};
  const PreparedScene prepared = prepare_scene(*s);
  const FrameOptions opt = FrameOptions{};
  Sequence seq(*s, prepared, opt, plan_sequence(*s));
  const Camera c1 = seq.camera_at(1);
  for (int k : {2, 7, 13, 24}) {
    const Camera c = seq.camera_at(k);
    EXPECT_NEAR(glm::length(c.eye - c.target), glm::length(c1.eye - c1.target), 1e-12) << k;
    EXPECT_NEAR(c.near_plane, c1.near_plane, 1e-12);
    EXPECT_NEAR(c.far_plane, c1.far_plane, 1e-12);
  }
  EXPECT_GT(glm::length(seq.camera_at(13).eye - c1.eye), 0.1);  // but it turns
}

// A frame is a function of its number: rendered out of order, or again, it is the same; and
// meshes moved by keys are moved back for frames where they rest.
TEST(sequence, frames_depend_on_their_number_alone) {
  const MeshGeometry cube = test::geometry_of({{make_cube(1.0)}});
  Scene s;
  s.source = "cube";
  s.meshes.push_back({});
  s.camera_given = true;
  s.camera.width = s.camera.height = 128;
  s.animation.has_frames = true;
  s.animation.frames = {1, 9};
  s.animation.meshes.push_back({0, {}, {{1, {{0, 0, 1}, 0.0}}, {9, {{0, 0, 1}, 80.0}}}, {}});
  PreparedScene prepared;
  prepared.geometry = cube;
  const FrameOptions opt;
  Sequence seq(s, prepared, opt, plan_sequence(s));
  SceneRenderers renderers(cube, opt);
  const FrameResult f5 = seq.render(5, renderers);
  const FrameResult f1 = seq.render(1, renderers);  // back at rest: the renderers move back
  const FrameResult f5_again = seq.render(5, renderers);
  auto ends = [](const FrameResult& r) {
    std::vector<glm::dvec2> v;
    for (const Segment& sg : r.segments) v.push_back(sg.a), v.push_back(sg.b);
    return v;
  };
  EXPECT_EQ(ends(f5), ends(f5_again));
  EXPECT_NE(ends(f5), ends(f1));
  SceneRenderers fresh(cube, opt);
  EXPECT_EQ(ends(seq.render(1, fresh)), ends(f1));
  EXPECT_GE(f5.stats.get_ms("pose"), 0.0);
}

// The distance cue's reference is the timeline's first frame, whichever frame is rendered.
TEST(sequence, the_state_holds_the_first_frames_cues) {
  std::optional<Scene> s = triceratops_scene();
  if (!s) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  s->animation.zoom = 2;
  s->has_render_frames = true;
  s->render_frames = {1, 10};
  const PreparedScene prepared = prepare_scene(*s);
  FrameOptions opt;
  opt.style.enabled = true;
  Style pen;  // a 1 px centerline widened by the distance cue alone
  pen.distance_cue = true;
  pen.width_px = 1.0;
  opt.style.styles = KindStyles::all(pen);
  Sequence seq(*s, prepared, opt, plan_sequence(*s));
  ASSERT_TRUE(seq.state().first_cues);
  SceneRenderers renderers(prepared.geometry, opt);
  const FrameResult last = seq.render(10, renderers);
  ASSERT_TRUE(last.state.first_cues);
  EXPECT_EQ(last.state.first_cues->meshes[0].px_per_unit, seq.state().first_cues->meshes[0].px_per_unit);
  const FrameResult first = seq.render(1, renderers);
  EXPECT_EQ(first.state.first_cues->meshes[0].px_per_unit, seq.state().first_cues->meshes[0].px_per_unit);
  // The first frame is its own reference (width 1); twice as near at the last frame, the
  // lines are about sqrt(2) wider (screen scale doubled, sqrt of it).
  for (const Stroke& st : first.frame.strokes(LayerKind::Lines)) EXPECT_DOUBLE_EQ(st.width, 1.0);
  for (const Stroke& st : last.frame.strokes(LayerKind::Lines)) EXPECT_NEAR(st.width, std::sqrt(2.0), 0.05);
}

// The sequence keeps the state each frame hands on: with randomized detection, every frame
// after the first starts from the silhouette edges of the frame before, tests fewer edges
// and reports what it found of the brute force's silhouette (detect.*, ms.detect_check);
// the same run twice draws the same lines.
TEST(sequence, randomized_detection_starts_from_the_frame_before) {
  std::optional<Scene> s = triceratops_scene();
  if (!s) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  s->animation.turntable_deg = 12;  // 2° a frame
  s->has_render_frames = true;
  s->render_frames = {1, 6};
  const PreparedScene prepared = prepare_scene(*s);
  FrameOptions opt;
  opt.detect.method = DetectMethod::Random;
  SceneRenderers renderers(prepared.geometry, opt);
  auto run = [&] {
    Sequence seq(*s, prepared, opt, plan_sequence(*s));
    EXPECT_TRUE(seq.state().silhouette_edges.empty());
    std::vector<FrameResult> out;
    for (int k = 1; k <= 6; ++k) {
      out.push_back(seq.render(k, renderers));
      EXPECT_EQ(seq.state().silhouette_edges, out.back().state.silhouette_edges);
      EXPECT_EQ(out.back().state.silhouette_edges.size(), out.back().stats.get_count("silhouette_edges"));
    }
    return out;
  };
  const std::vector<FrameResult> a = run(), b = run();
  const double edges = double(prepared.geometry.n_edges());
  for (size_t i = 0; i < a.size(); ++i) {
    const FrameStats& st = a[i].stats;
    EXPECT_GE(st.get_ms("detect_check", -1.0), 0.0);
    EXPECT_GE(st.get_count("detect.found_share", -1.0), 0.99) << i;
    EXPECT_LE(st.get_count("detect.found_share", 2.0), 1.0) << i;
    if (i == 0) {
      EXPECT_EQ(st.get_count("detect.edges_tested"), edges);  // nothing before it
    } else {
      EXPECT_LT(st.get_count("detect.edges_tested"), 0.75 * edges) << i;
    }
    ASSERT_EQ(a[i].segments.size(), b[i].segments.size());
    for (size_t j = 0; j < a[i].segments.size(); ++j) {
      EXPECT_EQ(a[i].segments[j].a, b[i].segments[j].a);
      EXPECT_EQ(a[i].segments[j].b, b[i].segments[j].b);
    }
  }
  EXPECT_NE(stats_json({a[1].stats}).find("\"detect\": {\"edges_tested\": "), std::string::npos);
  // The brute force reports neither (and its time is ms.detect alone).
  Sequence brute(*s, prepared, FrameOptions{}, plan_sequence(*s));
  SceneRenderers plain(prepared.geometry, FrameOptions{});
  const FrameResult r = brute.render(2, plain);
  EXPECT_EQ(r.stats.get_count("detect.edges_tested", -1.0), -1.0);
  EXPECT_EQ(r.stats.get_ms("detect_check", -1.0), -1.0);
  EXPECT_FALSE(brute.state().silhouette_edges.empty());
}
