#pragma once
// The camera, exactly as docs/design.md states: glm::lookAt(eye, target, up) and
// glm::perspective(radians(fovy), W / H, near, far) (or glm::ortho). Image space: x right,
// y down, origin top-left, output pixels: x = (x_ndc + 1) / 2 * W, y = (1 - y_ndc) / 2 * H.
#include <string>

#include <glm/glm.hpp>

namespace inkline {

struct Camera {
  glm::dvec3 eye{2.5, -2.5, 1.8};
  glm::dvec3 target{0.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 0.0, 1.0};
  double fovy_deg = 35.0;        // perspective: vertical field of view [degrees]
  bool orthographic = false;
  double ortho_height = 1.5;     // orthographic: world-space height of the view
  double near_plane = 0.0;       // [world units]; 0 = automatic from the scene bounds
  double far_plane = 0.0;        // [world units]; 0 = automatic from the scene bounds
  int width = 512;               // output size [px]
  int height = 512;

  glm::dmat4 view() const;
  glm::dmat4 projection() const;  // requires near_plane and far_plane set (> 0)
  glm::dmat4 view_projection() const { return projection() * view(); }
  glm::dvec3 view_dir() const;    // unit, from eye towards target
};

/// Why the camera cannot be used, in a phrase ("" when it can): the eye at the target, up
/// parallel to the view direction, or a view (and, when near and far are set, a projection)
/// that does not come out finite, as when eye and target are so far apart that their
/// distance overflows.
std::string camera_problem(const Camera& cam);

/// Sets automatic near/far planes (those left at 0) to enclose a bounding sphere.
Camera with_depth_range(Camera cam, glm::dvec3 centre, double radius);

/// Clip-space position to image space: (x px, y px, z_ndc). w must be > 0.
glm::dvec3 clip_to_image(const glm::dvec4& clip, double width, double height);

/// A point in world space to image space; z is NDC depth in [-1, 1] for visible points.
glm::dvec3 project_to_image(const glm::dmat4& view_projection, const glm::dvec3& p,
                            double width, double height);

/// Whether a face with unit normal n containing point p faces the camera (docs/design.md:
/// dot(n, eye - p) > 0 for perspective, dot(n, -view_dir) > 0 for orthographic).
bool is_front_facing(const Camera& cam, const glm::dvec3& n, const glm::dvec3& p);

}  // namespace inkline
