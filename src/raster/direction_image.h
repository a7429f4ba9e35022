#pragma once
// The direction image of the pen-and-ink paper (§3(2), Fig. 2d): at each pixel the stroke
// direction, the screen projection of cross(surface normal, viewing vector), as an angle in
// [−90°, 90°]: 0° along +x, counter-clockwise on screen (towards the top of the image)
// positive, ±90° parallel to the y axis.
#include <cmath>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "raster/shaded_mesh.h"

namespace inkline {

struct DirectionImage {
  int width = 0, height = 0;        // [output px]
  std::vector<float> angle_deg;     // row-major, row 0 at the top; 0 on the background
  /// When asked for (render's with_faces): the face seen at each pixel, as its index + 1
  /// (0 on the background), from the same depth test as the directions. What anchors a hatch
  /// stroke's centre to the surface (pen-and-ink §4). Empty otherwise.
  std::vector<uint32_t> face_ids;

  /// The face index seen at pixel (x, y), or -1 on the background, outside the image or when
  /// face_ids was not asked for.
  long face_at(int x, int y) const {
    if (face_ids.empty() || x < 0 || y < 0 || x >= width || y >= height) return -1;
    return long(face_ids[size_t(y) * size_t(width) + size_t(x)]) - 1;
  }

  float at(int x, int y) const { return angle_deg[size_t(y) * size_t(width) + size_t(x)]; }
  /// Unit image-space vector (x right, y down) of the direction at a pixel; its sign is
  /// arbitrary (a direction is a line, not an arrow).
  glm::dvec2 vector_at(int x, int y) const;
  /// The direction at a point p [output px], bilinear between the centres of the four pixels
  /// around it (as lines: the doubled angles are averaged), so that it moves continuously with
  /// p; `on(x, y)` says which pixels count (the object's). vector_at(floor(p)) where none does
  /// or they cancel.
  template <class On>
  glm::dvec2 vector_near(glm::dvec2 p, On on) const {
    return vector_near(p, on, [this](int x, int y) { return doubled_at(x, y); });
  }
  /// The same with the pixels' doubled-angle vectors from doubled(x, y), which must equal
  /// doubled_at(x, y) (a caller that samples often keeps them: hatch placement).
  template <class On, class Doubled>
  glm::dvec2 vector_near(glm::dvec2 p, On on, Doubled doubled) const;
  /// The unit vector of twice the angle at a pixel, (cos 2θ, sin 2θ): a direction as a line,
  /// which averages without regard to its sign.
  glm::dvec2 doubled_at(int x, int y) const {
    const double a2 = 2.0 * double(at(x, y)) * (3.14159265358979323846 / 180.0);
    return {std::cos(a2), std::sin(a2)};
  }
};

template <class On, class Doubled>
glm::dvec2 DirectionImage::vector_near(glm::dvec2 p, On on, Doubled doubled) const {
  const double fx = p.x - 0.5, fy = p.y - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const double ax = fx - x0, ay = fy - y0;
  glm::dvec2 sum(0.0);
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int x = x0 + dx, y = y0 + dy;
      if (x < 0 || y < 0 || x >= width || y >= height || !on(x, y)) continue;
      const double w = (dx ? ax : 1.0 - ax) * (dy ? ay : 1.0 - ay);
      sum += w * doubled(x, y);
    }
  if (glm::dot(sum, sum) < 1e-12) return vector_at(int(std::floor(p.x)), int(std::floor(p.y)));
  const double a = 0.5 * std::atan2(sum.y, sum.x);
  return {std::cos(a), -std::sin(a)};
}

/// Draws direction images of one ShadedMesh (its smooth normals) with the process-wide
/// context. The mesh must outlive the renderer.
class DirectionRenderer {
 public:
  explicit DirectionRenderer(const ShadedMesh& mesh);
  ~DirectionRenderer();
  DirectionRenderer(const DirectionRenderer&) = delete;
  DirectionRenderer& operator=(const DirectionRenderer&) = delete;

  /// The direction image seen by cam (near/far set). The viewing vector is point → eye
  /// (perspective) or −view_dir (orthographic); normals are flipped towards the viewer.
  /// Where the projection vanishes (normal towards the eye) the angle is 0°.
  /// with_faces: also the face ID of each pixel (a second pass).
  DirectionImage render(const Camera& cam, bool with_faces = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkline
