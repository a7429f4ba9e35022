#pragma once
// The ID reference image drawn on the CPU, without OpenGL: the same contract and the same
// rules as GlIdRasterizer (its reference, which the tests compare it with): near/far and
// guard-band clipping in clip space, positions snapped to 1/256 px, pixel-centre sampling
// with a top-left fill rule, window depth linear in screen space in a 32-bit float depth
// buffer, faces offset as glPolygonOffset(tol::kFaceOffsetFactor, kFaceOffsetUnits) and
// drawn with depth test less, then the feature edges as 1 px lines (diamond-exit rule) with
// less-or-equal. The image is drawn in bands of rows, the triangles binned per band, bands
// shared among threads; the result does not depend on the thread count.
#include <memory>
#include <vector>

#include "core/mesh_geometry.h"
#include "raster/id_rasterizer.h"

namespace inkline {

class CpuIdRasterizer final : public IdRasterizer {
 public:
  /// Pixels of one band (rows × width, at least one row): its float depth buffer and IDs,
  /// 512 KiB, stay in the core's cache while the band's triangles are drawn.
  static constexpr int kBandPixels = 1 << 16;
  /// One thread draws an image of up to this many pixels whole (one band), each face as
  /// soon as it is set up: no bins, and no list of set-up triangles (144 bytes each) written
  /// and read back, which for a mesh whose triangles cover a pixel or two cost more than the
  /// cache saved (docs/performance.md, "ID images without OpenGL"). Two threads sharing such an image
  /// by faces, each into an image of its own merged after, measured slower (armadillo at
  /// 512²: 7.1 ms against 5.5 on one): the drawing is bound by memory, not by the core.
  static constexpr long kOneBandMaxPixels = 1L << 20;  // [ID px], 1024²
  /// Threads used when none are asked for: the process's (--threads, core/parallel.h), and
  /// only for images of more than kThreadedMinPixels: below, waking a second thread on the
  /// shared 2-core machines cost more than it saved (docs/performance.md: at 512² and 2048²
  /// one thread was faster, at 4096² and 8192² two).
  static constexpr long kThreadedMinPixels = 1L << 23;  // [ID px], between 2048² and 4096²

  /// Keeps g's positions (relative to its bounding-box centre, in double), faces and edges'
  /// vertex pairs. threads: how many set up and draw (0: the default; given, they are used at
  /// every size).
  explicit CpuIdRasterizer(const MeshGeometry& g, int threads = 0);
  ~CpuIdRasterizer() override;

  IdImage render(const Camera& cam, const std::vector<FeatureEdge>& features,
                 double id_scale) override;
  /// Takes g's positions (g must have the same vertices, faces and edges).
  void move_to(const MeshGeometry& g) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkline
