// Tone image: Lambert on a lit plane (no acne), cast shadow of a cube, background mask.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/prepare_scene.h"
#include "raster/tone_image.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

namespace inkline {
namespace {

// Orthographic camera looking straight down at the z = 0 plane, y up on screen.
Camera top_down(const MeshGeometry& g, int size, double height) {
  Camera cam;
  cam.eye = {0, 0, 3};
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.orthographic = true;
  cam.ortho_height = height;
  cam.width = cam.height = size;
  return with_scene_depth_range(cam, g);
}

TEST(tone_image, lit_plane_is_lambert_without_acne) {
  const MeshGeometry g = test::geometry_of({{make_plane(1.0, 8)}});
  const Camera cam = top_down(g, 128, 1.5);
  const ShadedMesh mesh(g, ToneOptions{}.smooth_angle_deg);
  ToneRenderer r(mesh);
  for (const glm::dvec3 l : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 1), glm::dvec3(-1, 2, 1)}) {
    const ToneImage img = r.render(cam, l);
    const double expected = 255.0 * glm::normalize(l).z;
    size_t on = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        if (!img.on_object(x, y)) continue;
        ++on;
        ASSERT_NEAR(img.at(x, y), expected, 1.0) << x << "," << y;
      }
    // The plane covers 1/1.5 of each side: (128 / 1.5)^2 ≈ 7282 px.
    EXPECT_NEAR(double(on), 128.0 * 128.0 / 2.25, 200.0);
    EXPECT_FALSE(img.on_object(2, 2));  // background corner
    EXPECT_EQ(img.at(2, 2), 255);
  }
}

TEST(tone_image, cube_casts_a_shadow_on_the_plane) {
  Mesh scene = make_plane(2.0, 16);
  append_mesh(scene, make_cube(0.4), 1.0, {0.0, 0.0, 0.3});
  const MeshGeometry g = test::geometry_of({{scene}});
  const Camera cam = top_down(g, 200, 2.0);  // 100 px per unit, x right, y up
  const ShadedMesh mesh(g, ToneOptions{}.smooth_angle_deg);
  ToneRenderer r(mesh);
  const ToneImage img = r.render(cam, {1, 0, 1});
  auto px = [&](double x, double y) { return img.at(int(100 + x * 100), int(100 - y * 100)); };
  // The cube (z 0.1 … 0.5) throws its shadow towards −x, over x ∈ [−0.7, −0.2] beside it.
  EXPECT_LE(px(-0.45, 0.0), 1);
  EXPECT_NEAR(px(0.6, 0.0), 255 / std::sqrt(2.0), 1.0);
  EXPECT_NEAR(px(-0.45, 0.6), 255 / std::sqrt(2.0), 1.0);  // beside the shadow
  ToneOptions no_shadows;
  no_shadows.shadows = false;
  ToneRenderer flat(mesh, no_shadows);
  const ToneImage lit = flat.render(cam, {1, 0, 1});
  EXPECT_NEAR(lit.at(int(100 - 45), 100), 255 / std::sqrt(2.0), 1.0);
}

TEST(tone_image, sphere_is_dark_on_the_side_away_from_the_light) {
  const MeshGeometry g = test::geometry_of({{make_uv_sphere(0.5, 96, 48)}});
  const Camera cam = test::look_at(g, {0, -3, 0}, glm::dvec3(0.0), 128, 128, 30.0);
  const ShadedMesh mesh(g, ToneOptions{}.smooth_angle_deg);
  ToneRenderer r(mesh);
  const ToneImage img = r.render(cam, {1, 0, 0});  // from screen-right
  EXPECT_GT(img.at(100, 64), 180);
  EXPECT_GT(img.at(100, 64), img.at(80, 64));
  EXPECT_EQ(img.at(40, 64), 0);
  EXPECT_FALSE(img.on_object(2, 64));
}

}  // namespace
}  // namespace inkline
