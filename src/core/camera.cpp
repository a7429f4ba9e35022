#include "core/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/math.h"
#include "core/tolerances.h"

namespace inkline {

glm::dmat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::dmat4 Camera::projection() const {
  const double aspect = double(width) / double(height);
  if (orthographic) {
    const double h = ortho_height / 2.0, w = h * aspect;
    return glm::ortho(-w, w, -h, h, near_plane, far_plane);
  }
  return glm::perspective(radians(fovy_deg), aspect, near_plane, far_plane);
}

glm::dvec3 Camera::view_dir() const { return glm::normalize(target - eye); }

namespace {
template <class M>
bool all_finite(const M& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}
}  // namespace

std::string camera_problem(const Camera& cam) {
  const glm::dvec3 d = cam.target - cam.eye;
  if (!std::isfinite(glm::dot(d, d)))
    return "the eye and the target are too far apart (the view's arithmetic overflows)";
  if (d == glm::dvec3(0.0)) return "the eye is at the target";
  if (!(glm::length(glm::cross(glm::normalize(d), glm::normalize(cam.up))) >= tol::kMinUpViewSine))
    return "up is parallel to the view direction (target - eye), or zero";
  if (!all_finite(cam.view())) return "the view does not come out finite (coordinates too large)";
  if (cam.near_plane != 0.0 && cam.far_plane != 0.0 && !all_finite(cam.projection()))
    return "the projection does not come out finite (field of view, height or depth range too "
           "small or too large)";
  return "";
}

Camera with_depth_range(Camera cam, glm::dvec3 centre, double radius) {
  const double r = std::max(radius, tol::kMinBoundsRadius) * tol::kDepthRangeMargin;
  // Distance of the sphere's centre along the view direction.
  const double d = glm::dot(centre - cam.eye, cam.view_dir());
  double near_p = d - r, far_p = d + r;
  if (cam.orthographic) {
    // An orthographic camera may sit inside the scene; planes may be negative there, but
    // keep them ordered and apart.
    if (far_p <= near_p) far_p = near_p + r;
  } else {
    near_p = std::max(near_p, r * tol::kNearFractionOfRadius);
    far_p = std::max(far_p, near_p * 2.0);
  }
  if (cam.near_plane == 0.0) cam.near_plane = near_p;
  if (cam.far_plane == 0.0) cam.far_plane = far_p;
  return cam;
}

glm::dvec3 clip_to_image(const glm::dvec4& c, double width, double height) {
  const double x = c.x / c.w, y = c.y / c.w, z = c.z / c.w;
  return {(x + 1.0) * 0.5 * width, (1.0 - y) * 0.5 * height, z};
}

glm::dvec3 project_to_image(const glm::dmat4& vp, const glm::dvec3& p, double width,
                            double height) {
  return clip_to_image(vp * glm::dvec4(p, 1.0), width, height);
}

bool is_front_facing(const Camera& cam, const glm::dvec3& n, const glm::dvec3& p) {
  if (cam.orthographic) return glm::dot(n, -cam.view_dir()) > 0.0;
  return glm::dot(n, cam.eye - p) > 0.0;
}

}  // namespace inkline
