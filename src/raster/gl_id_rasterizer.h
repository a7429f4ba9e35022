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
  /// Largest side of the tiles an ID image is drawn in [px]: images up to it are drawn in
  /// one pass, larger ones tile by tile, each pixel exactly as one pass would draw it (GL
  /// memory: 8 bytes per tile pixel, 128 MiB).
  static constexpr int kTileSidePx = 4096;

  /// Uploads g's faces, keeps its edges' vertex pairs (for the feature lines) and compiles
  /// the shaders; then draws once, so that llvmpipe's start-up cost is paid here.
  /// tile_side_px: the tiles' largest side (tests draw small images in small tiles).
  explicit GlIdRasterizer(const MeshGeometry& g, int tile_side_px = kTileSidePx);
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
