// The strokes list across frames (pen-and-ink §4): a centre anchored to the surface moves with
// it, exactly; strokes that leave the object, go behind it or outlive their lifetime are
// dropped and counted; lifetimes and fades as documented.
#include <gtest/gtest.h>

#include <cmath>

#include "hatch/carry_strokes.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

namespace inkline {
namespace {

FrameOptions hatching() {
  FrameOptions fo;
  fo.hatch.enabled = true;
  return fo;
}

HatchStroke stroke_at(glm::dvec2 centre, int frames_left = 10) {
  HatchStroke s;
  s.centre = centre;
  s.frames_left = frames_left;
  return s;
}

MeshGeometry moved(MeshGeometry g, glm::dvec3 offset) {
  for (glm::dvec3& p : g.positions) p += offset;
  return g;
}

// The geometry turned by `deg` about the z axis through the origin.
MeshGeometry turned(MeshGeometry g, double deg) {
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  for (glm::dvec3& p : g.positions) p = {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
  for (glm::dvec3& n : g.face_normals) n = {c * n.x - s * n.y, s * n.x + c * n.y, n.z};
  return g;
}

}  // namespace

TEST(carry_strokes, a_centre_moves_with_its_surface_to_the_subpixel) {
  const MeshGeometry g = test::geometry_of({{make_plane(1.0, 8)}});
  const Camera cam = test::look_at(g, {0.3, -1.5, 2.0}, glm::dvec3(0.0), 256, 256, 40.0);
  SceneRenderers renderers(g, hatching());
  const DirectionImage here = renderers.direction().render(cam, true);
  ASSERT_EQ(here.face_ids.size(), size_t(256 * 256));
  std::vector<HatchStroke> list = {stroke_at({128.3, 121.7}), stroke_at({90.5, 140.25})};
  anchor_strokes(list, g, cam, here);
  for (const HatchStroke& s : list) {
    ASSERT_GE(s.face, 0);
    EXPECT_NEAR(s.bary.x + s.bary.y + s.bary.z, 1.0, 1e-12);
  }
  // Unmoved: the same point, to well under a pixel; a frame older, a frame less to live.
  MovedStrokes same = move_strokes(list, g, cam, here);
  ASSERT_EQ(same.strokes.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(same.strokes[i].centre.x, list[i].centre.x, 1e-6);
    EXPECT_NEAR(same.strokes[i].centre.y, list[i].centre.y, 1e-6);
    EXPECT_EQ(same.strokes[i].age, 1);
    EXPECT_EQ(same.strokes[i].frames_left, 9);
  }
  // The plane moved: each centre goes where its surface point projects.
  const glm::dvec3 shift(0.05, 0.02, 0.0);
  const MeshGeometry g2 = moved(g, shift);
  renderers.move_to(g2);
  const DirectionImage there = renderers.direction().render(cam, true);
  const MovedStrokes m = move_strokes(list, g2, cam, there);
  ASSERT_EQ(m.strokes.size(), 2u);
  EXPECT_EQ(m.dropped.dropped(), 0u);
  const glm::dmat4 vp = cam.view_projection();
  for (size_t i = 0; i < 2; ++i) {
    const glm::uvec3 f = g.faces[size_t(list[i].face)];
    const glm::dvec3 p = list[i].bary.x * g.positions[f[0]] + list[i].bary.y * g.positions[f[1]] +
                         list[i].bary.z * g.positions[f[2]];
    const glm::dvec3 before = project_to_image(vp, p, 256, 256), after = project_to_image(vp, p + shift, 256, 256);
    EXPECT_NEAR(before.x, list[i].centre.x, 1e-6);  // the anchor is the centre's own point
    EXPECT_NEAR(before.y, list[i].centre.y, 1e-6);
    EXPECT_NEAR(m.strokes[i].centre.x, after.x, 1e-9);
    EXPECT_NEAR(m.strokes[i].centre.y, after.y, 1e-9);
    EXPECT_GT(glm::length(m.strokes[i].centre - list[i].centre), 3.0);  // it did move
  }
}

TEST(carry_strokes, strokes_off_the_object_behind_it_or_out_of_life_are_dropped) {
  const MeshGeometry g = test::geometry_of({{make_uv_sphere(0.5, 64, 32)}});
  const Camera cam = test::look_at(g, {0.0, -3.0, 0.0}, glm::dvec3(0.0), 200, 200, 30.0);
  SceneRenderers renderers(g, hatching());
  const DirectionImage here = renderers.direction().render(cam, true);
  // The sphere's middle, a point near its right limb, and one on the background.
  std::vector<HatchStroke> list = {stroke_at({100.5, 100.5}), stroke_at({130.5, 100.5}), stroke_at({2.5, 2.5})};
  anchor_strokes(list, g, cam, here);
  EXPECT_GE(list[0].face, 0);
  EXPECT_GE(list[1].face, 0);
  EXPECT_EQ(list[2].face, -1);  // the background anchors nothing
  {  // Half a turn: the middle's point is now at the back, behind the front of the sphere.
    const MeshGeometry back = turned(g, 180.0);
    renderers.move_to(back);
    const MovedStrokes m = move_strokes(list, back, cam, renderers.direction().render(cam, true));
    EXPECT_EQ(m.dropped.hidden, 2u);
    EXPECT_EQ(m.dropped.off_surface, 1u);
    EXPECT_TRUE(m.strokes.empty());
  }
  {  // Moved out of the picture.
    const MeshGeometry away = moved(g, {5.0, 0.0, 0.0});
    renderers.move_to(away);
    const MovedStrokes m = move_strokes(list, away, cam, renderers.direction().render(cam, true));
    EXPECT_EQ(m.dropped.off_surface, 3u);
  }
  {  // A stroke in its last frame dies however well it would fit.
    renderers.move_to(g);
    list[0].frames_left = 0;
    const MovedStrokes m = move_strokes(list, g, cam, renderers.direction().render(cam, true));
    EXPECT_EQ(m.dropped.lifetime, 1u);
    ASSERT_EQ(m.strokes.size(), 1u);
    EXPECT_NEAR(m.strokes[0].centre.x, 130.5, 1e-6);
  }
}

TEST(carry_strokes, lifetimes_lie_above_the_minimum_and_depend_on_the_seed) {
  HatchOptions opt;
  opt.min_lifetime = 10;
  opt.lifetime_spread = 20;
  int lo = 1 << 30, hi = 0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    const int l = stroke_lifetime(hatch_seed(int(seed % 640), int(seed / 640)), opt);
    EXPECT_EQ(l, stroke_lifetime(hatch_seed(int(seed % 640), int(seed / 640)), opt));
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  EXPECT_EQ(lo, 10);
  EXPECT_EQ(hi, 29);
  opt.lifetime_spread = 0;
  EXPECT_EQ(stroke_lifetime(12345, opt), 10);
}

TEST(carry_strokes, strokes_fade_in_when_born_and_out_before_they_die) {
  EXPECT_DOUBLE_EQ(stroke_fade(0, 30, 3), 0.25);  // born
  EXPECT_DOUBLE_EQ(stroke_fade(1, 30, 3), 0.5);
  EXPECT_DOUBLE_EQ(stroke_fade(2, 30, 3), 0.75);
  EXPECT_DOUBLE_EQ(stroke_fade(3, 30, 3), 1.0);   // grown
  EXPECT_DOUBLE_EQ(stroke_fade(30, 2, 3), 0.75);  // dying
  EXPECT_DOUBLE_EQ(stroke_fade(30, 0, 3), 0.25);  // its last frame
  EXPECT_DOUBLE_EQ(stroke_fade(0, 0, 3), 0.25);
  EXPECT_DOUBLE_EQ(stroke_fade(0, 0, 0), 1.0);    // no fading
}

}  // namespace inkline
