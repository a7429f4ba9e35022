// Clipping shared by the visibility stages: an edge through the near plane keeps its front
// part, its parameters are perspective-correct, and an edge behind the eye is dropped.
#include "geom/clip.h"

#include <gtest/gtest.h>

using namespace inkline;

namespace {

Camera camera() {
  Camera cam;
  cam.eye = {0, -5, 0};
  cam.target = {0, 0, 0};
  cam.up = {0, 0, 1};
  cam.fovy_deg = 60;
  cam.width = cam.height = 100;
  cam.near_plane = 1.0;
  cam.far_plane = 20.0;
  return cam;
}

}  // namespace

TEST(clip_edge, inside_edge_is_kept_whole_and_t_is_perspective_correct) {
  const Camera cam = camera();
  const glm::dmat4 vp = cam.view_projection();
  const glm::dvec3 a(-1, 0, 0), b(1, 5, 0);  // recedes from the eye
  const auto e = geom::clip_edge(vp * glm::dvec4(a, 1), vp * glm::dvec4(b, 1), 100, 100);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->t0, 0.0);
  EXPECT_EQ(e->t1, 1.0);
  // The world midpoint projects nearer to the far end's image than the image midpoint does.
  const glm::dvec3 mid = project_to_image(vp, (a + b) * 0.5, 100, 100);
  const double s = glm::length(glm::dvec2(mid) - glm::dvec2(e->p0)) / glm::length(glm::dvec2(e->p1 - e->p0));
  EXPECT_NEAR(e->edge_t(s), 0.5, 1e-12);
  EXPECT_NEAR(e->screen_s(0.5), s, 1e-12);
  EXPECT_GT(s, 0.5);
}

TEST(clip_edge, near_plane_cuts_and_behind_the_eye_is_dropped) {
  const Camera cam = camera();
  const glm::dmat4 vp = cam.view_projection();
  // From behind the eye to in front of it: only the part beyond the near plane (y > -4) stays.
  const auto cut = geom::clip_edge(vp * glm::dvec4(0, -8, 0, 1), vp * glm::dvec4(0, 0, 0, 1), 100, 100);
  ASSERT_TRUE(cut);
  EXPECT_NEAR(cut->t0, 0.5, 1e-9);  // y = -8 + 8 t = -4
  EXPECT_EQ(cut->t1, 1.0);
  EXPECT_NEAR(cut->p0.z, -1.0, 1e-9);  // on the near plane
  EXPECT_FALSE(geom::clip_edge(vp * glm::dvec4(0, -9, 0, 1), vp * glm::dvec4(1, -6, 0, 1), 100, 100));
  EXPECT_FALSE(geom::clip_edge(vp * glm::dvec4(0, 30, 0, 1), vp * glm::dvec4(1, 40, 0, 1), 100, 100));
}
