#include "animate/pose.h"

#include <glm/gtc/matrix_transform.hpp>

#include "animate/interpolate.h"
#include "core/math.h"

namespace inkline::animate {
namespace {

// The fraction of a turn frame k is at: (k − first) / N, so a whole turn over N frames loops
// without repeating the first frame.
double turn_fraction(const FrameRange& t, int frame) { return double(frame - t.first) / t.count(); }

}  // namespace

glm::dmat4 rotation_about(glm::dvec3 point, glm::dvec3 dir, double deg) {
  return glm::translate(glm::dmat4(1.0), point) * glm::rotate(glm::dmat4(1.0), radians(deg), glm::normalize(dir)) *
         glm::translate(glm::dmat4(1.0), -point);
}

FramePose pose_at(const Animation& a, const FrameRange& timeline, const Camera& camera,
                  const TurnAxis& turn_axis, glm::dvec3 light_dir, size_t mesh_count, int frame) {
  const double t = frame;
  const Interpolation mode = a.interpolation;
  FramePose p;
  p.camera = camera;
  Camera& cam = p.camera;
  if (!a.eye.empty()) cam.eye = sample(a.eye, t, mode);
  if (!a.target.empty()) cam.target = sample(a.target, t, mode);
  if (!a.up.empty()) cam.up = sample_direction(a.up, t, mode);
  if (!a.fov.empty()) cam.fovy_deg = sample(a.fov, t, mode);
  p.light_dir = a.light.empty() ? light_dir : sample_direction(a.light, t, mode);

  p.motion.assign(mesh_count, glm::dmat4(1.0));
  for (const MeshKeys& m : a.meshes) {
    if (m.mesh >= mesh_count) continue;
    glm::dmat4 motion(1.0);
    if (!m.translate.empty()) motion = glm::translate(motion, sample(m.translate, t, mode));
    if (!m.rotate.empty()) motion = motion * glm::mat4_cast(sample_rotation(m.rotate, t, mode));
    if (!m.scale.empty()) motion = glm::scale(motion, sample(m.scale, t, mode));
    p.motion[m.mesh] = motion;
  }

  const glm::dvec3 centre = turn_axis.point, axis = glm::normalize(turn_axis.dir);
  const double f = turn_fraction(timeline, frame);
  // The camera turned by −deg about the axis.
  auto orbit = [&](double deg) {
    const glm::dmat4 turn = rotation_about(centre, axis, -deg * f);
    cam.eye = glm::dvec3(turn * glm::dvec4(cam.eye, 1.0));
    cam.target = glm::dvec3(turn * glm::dvec4(cam.target, 1.0));
    cam.up = glm::dvec3(turn * glm::dvec4(cam.up, 0.0));
  };
  double light_turn = a.light_turn_deg;
  if (a.turntable_deg != 0.0 && a.meshes.empty()) {
    // The whole scene turns under a light fixed in the world: the same picture as the camera
    // and the light turning the other way about the axis, drawn without moving a mesh.
    orbit(a.turntable_deg);
    light_turn -= a.turntable_deg;
  } else if (a.turntable_deg != 0.0) {
    const glm::dmat4 turn = rotation_about(centre, axis, a.turntable_deg * f);
    for (glm::dmat4& m : p.motion) m = turn * m;
  }
  if (a.orbit_deg != 0.0) orbit(a.orbit_deg);
  if (a.zoom != 1.0 && timeline.last > timeline.first) {
    const double s = 1.0 + (1.0 / a.zoom - 1.0) * double(frame - timeline.first) / (timeline.last - timeline.first);
    cam.eye = cam.target + (cam.eye - cam.target) * s;
  }
  if (light_turn != 0.0)
    p.light_dir = glm::dvec3(rotation_about(glm::dvec3(0.0), axis, light_turn * f) * glm::dvec4(p.light_dir, 0.0));

  for (const glm::dmat4& m : p.motion) p.meshes_move = p.meshes_move || m != glm::dmat4(1.0);
  return p;
}

}  // namespace inkline::animate
