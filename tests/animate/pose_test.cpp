// The pose of a frame: the shorthands' exact meanings (issue 11), and the geometry moved.
#include "animate/pose.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "animate/pose_geometry.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;
using namespace inkline::animate;

namespace {

Camera camera() {
  Camera cam;
  cam.eye = {4, 0, 1};
  cam.target = {0, 0, 0};
  cam.up = {0, 0, 1};
  return cam;
}

void expect_near(glm::dvec3 a, glm::dvec3 b, double tol = 1e-12) {
  EXPECT_NEAR(glm::length(a - b), 0.0, tol) << a.x << "," << a.y << "," << a.z;
}

}  // namespace

TEST(pose, turntable_and_orbit) {
  const FrameRange t{1, 4};  // N = 4: frames at 0°, 90°, 180°, 270°
  const TurnAxis axis{{0, 0, 0}, {0, 0, 1}};
  // A turntable of the whole scene is posed as the camera and the light turning back.
  Animation a;
  a.turntable_deg = 360;
  const FramePose p = pose_at(a, t, camera(), axis, {1, 0, 0}, 2, 2);
  EXPECT_FALSE(p.meshes_move);
  expect_near(p.camera.eye, {0, -4, 1});  // −90° about z
  expect_near(p.light_dir, {0, -1, 0});   // the light fixed in the world, seen from the mesh
  // An orbit turns the camera the same way, the light stays.
  Animation o;
  o.orbit_deg = 360;
  const FramePose q = pose_at(o, t, camera(), axis, {1, 0, 0}, 2, 2);
  EXPECT_FALSE(q.meshes_move);
  expect_near(q.camera.eye, p.camera.eye, 0.0);  // the very same numbers
  expect_near(q.camera.up, {0, 0, 1});
  expect_near(q.light_dir, {1, 0, 0});
  // With mesh keys, the turntable moves the meshes: +90° about z at frame 2, camera fixed.
  Animation m = a;
  m.meshes.push_back({1, {{1, {0, 0, 0}}}, {}, {}});
  const FramePose r = pose_at(m, t, camera(), axis, {1, 0, 0}, 2, 2);
  ASSERT_EQ(r.motion.size(), 2u);
  EXPECT_TRUE(r.meshes_move);
  expect_near(glm::dvec3(r.motion[0] * glm::dvec4(1, 0, 0, 1)), {0, 1, 0});
  expect_near(r.camera.eye, camera().eye);
  expect_near(r.light_dir, {1, 0, 0});
  // Both ways show the same: the turned mesh from the fixed camera, the mesh from the turned one.
  const glm::dvec3 point(0.3, -0.2, 0.5);
  const glm::dvec3 seen_turned = project_to_image(camera().view(), glm::dvec3(r.motion[0] * glm::dvec4(point, 1)), 1, 1);
  const glm::dvec3 seen_orbit = project_to_image(q.camera.view(), point, 1, 1);
  expect_near(seen_turned, seen_orbit, 1e-12);
  EXPECT_FALSE(pose_at(m, t, camera(), axis, {1, 0, 0}, 2, 1).meshes_move);  // frame 1: 0°
}

TEST(pose, zoom_and_light_turn) {
  Animation a;
  a.zoom = 2;
  a.light_turn_deg = 180;
  const FrameRange t{10, 20};
  const TurnAxis axis{{0, 0, 0}, {0, 0, 1}};
  const Camera cam = camera();
  const double d0 = glm::length(cam.eye - cam.target);
  EXPECT_NEAR(glm::length(pose_at(a, t, cam, axis, {1, 0, 0}, 1, 10).camera.eye), d0, 1e-12);
  EXPECT_NEAR(glm::length(pose_at(a, t, cam, axis, {1, 0, 0}, 1, 15).camera.eye), d0 * 0.75, 1e-12);
  EXPECT_NEAR(glm::length(pose_at(a, t, cam, axis, {1, 0, 0}, 1, 20).camera.eye), d0 * 0.5, 1e-12);
  // Light turn: 180° over N = 11 frames, so frame 15 is at 180 · 5 / 11 degrees.
  const glm::dvec3 l = pose_at(a, t, cam, axis, {1, 0, 0}, 1, 15).light_dir;
  const double angle = std::atan2(l.y, l.x) * 180.0 / 3.14159265358979323846;
  EXPECT_NEAR(angle, 180.0 * 5.0 / 11.0, 1e-9);
}

TEST(pose, keys_override_the_scene_camera_and_hold_outside) {
  Animation a;
  a.interpolation = Interpolation::Linear;
  a.eye = {{1, {5, 0, 0}}, {11, {0, 5, 0}}};
  a.fov = {{1, 30.0}, {11, 50.0}};
  a.meshes.push_back({1, {{1, {0, 0, 0}}, {11, {0, 0, 2}}}, {}, {}});
  const FrameRange t{1, 11};
  const FramePose p = pose_at(a, t, camera(), {}, {0, 0, 1}, 2, 6);
  expect_near(p.camera.eye, {2.5, 2.5, 0});
  EXPECT_DOUBLE_EQ(p.camera.fovy_deg, 40.0);
  expect_near(p.camera.target, camera().target);  // not keyed: the scene's
  EXPECT_EQ(p.motion[0], glm::dmat4(1.0));
  expect_near(glm::dvec3(p.motion[1] * glm::dvec4(0, 0, 0, 1)), {0, 0, 1});
  expect_near(pose_at(a, t, camera(), {}, {0, 0, 1}, 2, 40).camera.eye, {0, 5, 0});
}

TEST(pose_geometry, moves_positions_normals_and_bounds_and_keeps_still_meshes) {
  const MeshGeometry rest = test::geometry_of({{make_cube(1.0)}, {make_cube(1.0), 1.0, {3, 0, 0}}});
  const glm::dmat4 turn = rotation_about({0, 0, 0}, {0, 0, 1}, 90);
  const MeshGeometry g = pose_geometry(rest, {turn, glm::dmat4(1.0)});
  ASSERT_EQ(g.positions.size(), rest.positions.size());
  for (size_t f = 0; f < g.faces.size(); ++f) {
    const bool first = g.face_mesh[f] == 0;
    const glm::dvec3 want = first ? glm::dvec3(turn * glm::dvec4(rest.face_normals[f], 0)) : rest.face_normals[f];
    expect_near(g.face_normals[f], want, 1e-12);
    if (!first) {
      EXPECT_EQ(g.positions[g.faces[f][0]], rest.positions[rest.faces[f][0]]);  // exactly
    }
  }
  for (size_t e = 0; e < g.edges.size(); ++e) EXPECT_EQ(g.edges[e].normal_cos, rest.edges[e].normal_cos);
  // A squash and a shear change the angles between normals: the cosines are recomputed.
  glm::dmat4 shear(1.0);
  shear[1][0] = 0.5;  // x += y / 2
  const MeshGeometry squashed =
      pose_geometry(rest, {shear * glm::scale(glm::dmat4(1.0), glm::dvec3(1, 1, 0.5)), glm::dmat4(1.0)});
  double z_lo = INFINITY, z_hi = -INFINITY;  // of the squashed cube
  for (size_t f = 0; f < squashed.faces.size(); ++f)
    if (squashed.face_mesh[f] == 0)
      for (int k = 0; k < 3; ++k) {
        z_lo = std::min(z_lo, squashed.positions[squashed.faces[f][k]].z);
        z_hi = std::max(z_hi, squashed.positions[squashed.faces[f][k]].z);
      }
  EXPECT_NEAR(z_hi - z_lo, 0.5, 1e-12);
  bool recomputed = false;  // its sheared sides meet the others at other angles
  for (size_t e = 0; e < squashed.edges.size(); ++e)
    recomputed = recomputed || squashed.edges[e].normal_cos != rest.edges[e].normal_cos;
  EXPECT_TRUE(recomputed);
  const std::vector<Sphere> spheres = mesh_spheres(rest, 2);
  EXPECT_NEAR(spheres[1].centre.x, 3.0, 1e-12);
  EXPECT_NEAR(spheres[0].radius, std::sqrt(3.0) / 2, 1e-12);
  const Sphere moved = moved_bounds(spheres, {turn, glm::dmat4(1.0)});
  EXPECT_GE(moved.radius, 1.5 + std::sqrt(3.0) / 2 - 1e-12);  // holds both cubes
}
