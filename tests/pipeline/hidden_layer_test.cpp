// The hidden layer (--hidden) on a cube, in both visibility modes: no hidden line seen from
// the front (the back edges lie under the front ones), exactly the three back edges seen
// from a corner; and nothing of the visible drawing changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/frame.h"
#include "pipeline/render_frame.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

namespace inkline {
namespace {

MeshGeometry cube() { return test::geometry_of({{make_cube(1.0)}}); }

Camera ortho(const MeshGeometry& g, glm::dvec3 eye, glm::dvec3 up = {0, 0, 1}) {
  Camera cam = test::look_at(g, eye, glm::dvec3(0.0), 400, 400);
  cam.up = up;
  cam.orthographic = true;
  cam.ortho_height = 2.0;
  return cam;
}

FrameOptions hidden_opt(VisibilityMode mode) {
  FrameOptions opt;
  opt.visibility_mode = mode;
  opt.detect.hidden = true;
  return opt;
}

double stroke_length(const Stroke& s) {
  double L = 0.0;
  for (size_t i = 0; i + 1 < s.points.size(); ++i) L += glm::length(s.points[i + 1] - s.points[i]);
  return L;
}

glm::dvec2 project(const Camera& cam, glm::dvec3 p) {
  return glm::dvec2(clip_to_image(cam.view_projection() * glm::dvec4(p, 1.0), cam.width, cam.height));
}

class CubeHidden : public ::testing::TestWithParam<VisibilityMode> {};

TEST_P(CubeHidden, front_view_has_no_hidden_lines) {
  const MeshGeometry g = cube();
  const FrameResult r = test::render(g, ortho(g, {0, -3, 0}), hidden_opt(GetParam()));
  const Layer* hidden = r.frame.find(LayerKind::Hidden);
  ASSERT_NE(hidden, nullptr);
  EXPECT_EQ(hidden->name, "hidden");
  EXPECT_TRUE(hidden->strokes.empty());
}

TEST_P(CubeHidden, iso_view_has_exactly_the_three_back_edges) {
  const MeshGeometry g = cube();
  const Camera cam = ortho(g, {3, -3, 3});
  const FrameResult r = test::render(g, cam, hidden_opt(GetParam()));
  const Layer* hidden = r.frame.find(LayerKind::Hidden);
  ASSERT_NE(hidden, nullptr);
  ASSERT_EQ(hidden->strokes.size(), 3u);
  // The hidden corner (-0.5, 0.5, -0.5) and its three edges, to (0.5, 0.5, -0.5) and so on.
  const glm::dvec3 corner(-0.5, 0.5, -0.5);
  const double edge_px = glm::length(project(cam, corner) - project(cam, corner + glm::dvec3(1, 0, 0)));
  for (const Stroke& s : hidden->strokes) {
    EXPECT_EQ(s.points.size(), 2u);
    // Less what lies within 0.5 px of the visible lines at both ends (they meet there at 60°).
    EXPECT_NEAR(stroke_length(s), edge_px, 2 * 0.5 / std::sin(glm::radians(60.0)) + 0.05);
    EXPECT_LT(s.width, 1.5);      // thinner than the visible lines
    EXPECT_FALSE(s.dash.empty());  // and dashed
  }
  // The layer draws under the lines.
  const auto at = [&](LayerKind k) {
    return std::find_if(r.frame.layers.begin(), r.frame.layers.end(), [k](const Layer& l) { return l.kind == k; }) -
           r.frame.layers.begin();
  };
  EXPECT_LT(at(LayerKind::Hidden), at(LayerKind::Lines));
}

TEST_P(CubeHidden, visible_lines_do_not_change) {
  const MeshGeometry g = cube();
  const Camera cam = ortho(g, {3, -3, 3});
  FrameOptions plain = hidden_opt(GetParam());
  plain.detect.hidden = false;
  const FrameResult a = test::render(g, cam, plain), b = test::render(g, cam, hidden_opt(GetParam()));
  EXPECT_EQ(a.frame.find(LayerKind::Hidden), nullptr);
  const Layer *la = a.frame.find(LayerKind::Lines), *lb = b.frame.find(LayerKind::Lines);
  ASSERT_EQ(la->strokes.size(), lb->strokes.size());
  for (size_t i = 0; i < la->strokes.size(); ++i) EXPECT_EQ(la->strokes[i].points, lb->strokes[i].points);
}

INSTANTIATE_TEST_SUITE_P(modes, CubeHidden, ::testing::Values(VisibilityMode::IdImage, VisibilityMode::Exact),
                         [](const auto& info) { return info.param == VisibilityMode::Exact ? "exact" : "id"; });

// Stats: what was found, kept and left out.
TEST(hidden_layer, stats) {
  const MeshGeometry g = cube();
  const FrameResult r = test::render(g, ortho(g, {3, -3, 3}), hidden_opt(VisibilityMode::Exact));
  auto count = [&](const std::string& k) {
    for (const auto& [key, v] : r.stats.counts)
      if (key == k) return v;
    return -1.0;
  };
  EXPECT_EQ(count("hidden.segments"), 3.0);
  EXPECT_EQ(count("hidden.paths"), 3.0);
  EXPECT_GT(count("hidden.length_px"), 400.0);
  EXPECT_NEAR(count("hidden.dropped_on_visible_px"), 6 * 0.5 / std::sin(glm::radians(60.0)), 0.05);
  EXPECT_TRUE(std::any_of(r.stats.ms.begin(), r.stats.ms.end(), [](const auto& m) { return m.first == "hidden"; }));
}

}  // namespace
}  // namespace inkline
