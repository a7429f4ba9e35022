#pragma once
// The ID reference image (hybrid paper §5.1, after Kowalski et al.): every face and every
// feature edge drawn in a colour that is its unique 32-bit ID, depth-tested, with faces
// pushed back so that an edge drawn on its own faces wins and a hidden one does not.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"

namespace inkline {

struct IdImage {
  static constexpr uint32_t kBackground = 0;
  int width = 0, height = 0;   // [ID px]
  double scale_x = 1.0;        // ID px per output px, horizontally
  double scale_y = 1.0;        // ID px per output px, vertically
  uint32_t n_faces = 0;        // IDs 1..n_faces are faces; n_faces + 1 + k is feature k
  std::vector<uint32_t> ids;   // row-major, row 0 at the top (image-space convention)

  uint32_t at(int x, int y) const {
    return (x < 0 || y < 0 || x >= width || y >= height) ? kBackground
                                                          : ids[size_t(y) * size_t(width) + size_t(x)];
  }
  bool is_feature(uint32_t id) const { return id > n_faces; }
  uint32_t feature_index(uint32_t id) const { return id - n_faces - 1; }
};

/// Draws ID images of one MeshGeometry; the faces are uploaded once, at construction, so
/// later frames redraw without re-uploading. Uses the process-wide OSMesa context.
class IdRenderer {
 public:
  explicit IdRenderer(const MeshGeometry& g);  // uploads g and compiles the shaders
  ~IdRenderer();
  IdRenderer(const IdRenderer&) = delete;
  IdRenderer& operator=(const IdRenderer&) = delete;

  /// The ID image of g (the geometry given at construction) seen by cam, whose near/far
  /// planes must be set, at id_scale × the camera's output size. Throws InputError when
  /// the image would exceed the OpenGL size limit or the IDs would exceed 32 bits.
  IdImage render(const Camera& cam, const MeshGeometry& g,
                 const std::vector<FeatureEdge>& features, double id_scale);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkline
