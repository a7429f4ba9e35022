#pragma once
// The ID reference image drawn with OpenGL (OSMesa llvmpipe, the process-wide context): the
// faces are uploaded once, at construction, so later frames redraw without re-uploading.
#include <memory>
#include <vector>

#include "core/mesh_geometry.h"
#include "raster/id_rasterizer.h"

namespace inkline {

class GlIdRasterizer final : public IdRasterizer {
 public:
  /// Uploads g's faces, keeps its edges' vertex pairs (for the feature lines) and compiles
  /// the shaders; then draws once, so that llvmpipe's start-up cost is paid here.
  explicit GlIdRasterizer(const MeshGeometry& g);
  ~GlIdRasterizer() override;

  IdImage render(const Camera& cam, const std::vector<FeatureEdge>& features,
                 double id_scale) override;
  /// Uploads g's positions over the old ones (g must have the same vertices, faces, edges).
  void move_to(const MeshGeometry& g) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkline
