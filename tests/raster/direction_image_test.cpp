// Direction image: cross(normal, view) projected, on a plane and a sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "pipeline/prepare_scene.h"
#include "raster/direction_image.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

namespace inkline {
namespace {

double fold(double a) {
  while (a > 90) a -= 180;
  while (a < -90) a += 180;
  return a;
}

TEST(direction_image, oblique_plane_is_horizontal) {
  // n = +z, v = (0, 1, 1)/√2 towards the eye: cross = (−1, 0, 0)/√2, the screen x axis.
  const MeshGeometry g = test::geometry_of({{make_plane(1.0, 4)}});
  Camera cam = test::look_at(g, {0, -2, 2}, glm::dvec3(0.0), 96, 96, 40.0);
  cam.orthographic = true;
  const ShadedMesh mesh(g, 60.0);
  DirectionRenderer r(mesh);
  const DirectionImage img = r.render(cam);
  EXPECT_NEAR(img.at(48, 48), 0.0, 0.05);
  EXPECT_NEAR(img.vector_at(48, 48).x, 1.0, 1e-4);
}

TEST(direction_image, sphere_strokes_circle_the_view_axis) {
  // Orthographic view of a sphere: the direction at a pixel is perpendicular to the ray from
  // the disc's centre (strokes run along circles around it).
  const MeshGeometry g = test::geometry_of({{make_uv_sphere(0.5, 128, 64)}});
  Camera cam = test::look_at(g, {0, -3, 0.5}, glm::dvec3(0.0), 128, 128, 30.0);
  cam.orthographic = true;
  cam.ortho_height = 1.28;  // 100 px per unit: disc radius 50 px around (64, 64)
  const ShadedMesh mesh(g, 60.0);
  DirectionRenderer r(mesh);
  const DirectionImage img = r.render(cam);
  int checked = 0;
  for (int y = 0; y < 128; y += 3)
    for (int x = 0; x < 128; x += 3) {
      const double dx = x + 0.5 - 64, dy = y + 0.5 - 64, rad = std::hypot(dx, dy);
      if (rad < 10 || rad > 40) continue;
      const double expected = fold(degrees(std::atan2(-dy, dx)) + 90);
      const double diff = std::abs(fold(img.at(x, y) - expected));
      EXPECT_LT(diff, 4.0) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace inkline
