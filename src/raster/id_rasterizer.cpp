#include "raster/id_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/errors.h"

namespace inkline {

IdImage empty_id_image(const Camera& cam, double id_scale, size_t n_faces) {
  IdImage img;
  img.width = std::max(1, int(std::lround(cam.width * id_scale)));
  img.height = std::max(1, int(std::lround(cam.height * id_scale)));
  img.scale_x = double(img.width) / cam.width;
  img.scale_y = double(img.height) / cam.height;
  img.n_faces = uint32_t(n_faces);
  return img;
}

void check_id_count(size_t n_faces, size_t n_features) {
  if (double(n_faces) + double(n_features) + 1.0 > double(std::numeric_limits<uint32_t>::max()))
    throw InputError("scene has too many faces and edges for 32-bit IDs");
}

}  // namespace inkline
