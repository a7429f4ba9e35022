#pragma once
// The direction image of the pen-and-ink paper (§3(2), Fig. 2d): at each pixel the stroke
// direction, the screen projection of cross(surface normal, viewing vector), as an angle in
// [−90°, 90°]: 0° along +x, counter-clockwise on screen (towards the top of the image)
// positive, ±90° parallel to the y axis.
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "raster/shaded_mesh.h"

namespace inkline {

struct DirectionImage {
  int width = 0, height = 0;        // [output px]
  std::vector<float> angle_deg;     // row-major, row 0 at the top; 0 on the background

  float at(int x, int y) const { return angle_deg[size_t(y) * size_t(width) + size_t(x)]; }
  /// Unit image-space vector (x right, y down) of the direction at a pixel; its sign is
  /// arbitrary (a direction is a line, not an arrow).
  glm::dvec2 vector_at(int x, int y) const;
};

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
  DirectionImage render(const Camera& cam);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkline
