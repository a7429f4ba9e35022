#pragma once
// Options of the visibility stage (src/visibility/): which method decides what is seen, and
// the parameters of each.
#include <cstdint>

namespace inkline {

/// How render_frame decides visibility.
enum class VisibilityMode : uint8_t {
  IdImage,  // the paper's ID reference image (fast; accuracy set by id-scale)
  Exact,    // object space, visibility/exact_visibility.h (the reference; slower)
};

/// What draws the ID image (raster/scene_renderers.h).
enum class IdRaster : uint8_t {
  Gl,   // OpenGL (OSMesa llvmpipe): the reference
  Cpu,  // inkline's own scanline rasterizer (raster/cpu_id_rasterizer.h): no OpenGL
};

/// The ID-image method (hybrid paper §5.1).
struct VisibilityOptions {
  /// Who draws the ID image (--id-raster, <visibility id-raster>).
  IdRaster id_raster = IdRaster::Cpu;
  /// An edge "shows up" at a point when its ID is found there or within this distance
  /// along the image-space perpendicular (the paper: "within two pixels in practice").
  int probe_px = 2;  // [ID-image px]
};

/// The exact object-space method.
struct ExactVisibilityOptions {
  /// Side of the square image-space grid cells that index the occluders is
  /// max(W, H) / cells_per_side, with cells_per_side = clamp(sqrt(faces), min, max).
  int min_cells_per_side = 8;
  int max_cells_per_side = 512;
};

}  // namespace inkline
