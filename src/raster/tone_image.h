#pragma once
// The tone image of the pen-and-ink paper (§3(2), Fig. 2a): the model lit by an infinite
// light, with cast shadows from a shadow map, as grayscale 0 (black) … 255 (white) at the
// output resolution, plus a mask of the pixels the object covers.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "options/hatch_options.h"
#include "raster/shaded_mesh.h"

namespace inkline {

struct ToneImage {
  int width = 0, height = 0;       // [output px]
  std::vector<uint8_t> tone;       // row-major, row 0 at the top; 255 on the background
  std::vector<uint8_t> object;     // 1 where the object covers the pixel centre, 0 background

  uint8_t at(int x, int y) const { return tone[size_t(y) * size_t(width) + size_t(x)]; }
  bool on_object(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height && object[size_t(y) * size_t(width) + size_t(x)];
  }
};

/// Draws tone images of one ShadedMesh with the process-wide OSMesa context; holds the
/// shadow map and the programs. The mesh must outlive the renderer.
class ToneRenderer {
 public:
  ToneRenderer(const ShadedMesh& mesh, const ToneOptions& opt = {});
  ~ToneRenderer();
  ToneRenderer(const ToneRenderer&) = delete;
  ToneRenderer& operator=(const ToneRenderer&) = delete;

  /// The tone image seen by cam (near/far set), lit from light_dir (world direction towards
  /// the light, need not be unit; zero = no light: every object pixel gets the ambient tone).
  /// Faces seen from their back are shaded with the flipped normal (two-sided).
  ToneImage render(const Camera& cam, glm::dvec3 light_dir);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inkline
