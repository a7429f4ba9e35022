#pragma once
// What makes ID reference images: the plug point for ID rasterizers. The CPU one
// (cpu_id_rasterizer.h, the default) draws without OpenGL, the OpenGL one
// (gl_id_rasterizer.h) with OSMesa; another (a GPU context) implements this and the pipeline
// takes it unchanged.
#include <cstddef>
#include <vector>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "raster/id_image.h"

namespace inkline {

class IdRasterizer {
 public:
  virtual ~IdRasterizer() = default;

  /// The ID image of the geometry the rasterizer was made for, seen by cam (near/far set),
  /// at id_scale × the camera's output size: faces pushed back so that an edge drawn on its
  /// own faces wins the depth test and a hidden one does not; face f has ID f + 1 and
  /// feature k ID n_faces + 1 + k. Throws InputError when the image would be too large or
  /// the IDs would exceed 32 bits.
  virtual IdImage render(const Camera& cam, const std::vector<FeatureEdge>& features,
                         double id_scale) = 0;

  /// The geometry moved (the same faces and edges at new positions, e.g. the next frame of
  /// an animation): what later images draw.
  virtual void move_to(const MeshGeometry& g) = 0;
};

/// The image an IdRasterizer::render fills, before its pixels: id_scale × the camera's output
/// size (at least 1 px a side), its scales and face count (ids left empty).
IdImage empty_id_image(const Camera& cam, double id_scale, size_t n_faces);

/// Throws InputError when n_faces faces and n_features features (and the background) would
/// not all have 32-bit IDs.
void check_id_count(size_t n_faces, size_t n_features);

}  // namespace inkline
