// Per-mesh cues: depth range and the distance cue's screen scale.
#include "stylize/style_frame.h"

#include <gtest/gtest.h>

#include "scene/build_geometry.h"
#include "scene/procedural_mesh.h"
#include "stylize/stroke_ops.h"

using namespace inkline;

namespace {

Camera camera_at(double distance) {
  Camera cam;
  cam.eye = glm::dvec3(0.0, -distance, 0.0);
  cam.target = glm::dvec3(0.0);
  cam.up = glm::dvec3(0.0, 0.0, 1.0);
  cam.near_plane = 0.1;
  cam.far_plane = 100.0;
  return cam;
}

}  // namespace

TEST(style_frame, distance_cue_doubles_when_4x_closer) {
  MeshGeometry g;
  append_geometry(g, make_uv_sphere(0.5, 32, 16), glm::dmat4(1.0), 0);
  const StyleFrame far = style_frame(g, camera_at(8.0));
  const StyleFrame near = style_frame(g, camera_at(2.0));
  ASSERT_EQ(far.meshes.size(), 1u);
  EXPECT_NEAR(near.meshes[0].px_per_unit / far.meshes[0].px_per_unit, 4.0, 1e-9);
  EXPECT_NEAR(distance_cue_factor(near.meshes[0].px_per_unit, far.meshes[0].px_per_unit), 2.0, 1e-9);
}

TEST(style_frame, depth_range_per_mesh) {
  MeshGeometry g;
  append_geometry(g, make_uv_sphere(0.5, 32, 16), glm::dmat4(1.0), 0);
  append_geometry(g, make_cube(0.2), glm::dmat4(1.0), 1);
  const StyleFrame f = style_frame(g, camera_at(3.0));
  ASSERT_EQ(f.meshes.size(), 2u);
  EXPECT_LT(f.meshes[0].z_min, f.meshes[1].z_min);  // the sphere reaches nearer
  EXPECT_GT(f.meshes[0].z_max, f.meshes[1].z_max);
  EXPECT_LT(f.meshes[0].z_min, f.meshes[0].z_max);
}
