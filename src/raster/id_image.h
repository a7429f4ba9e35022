#pragma once
// The ID reference image (hybrid paper §5.1, after Kowalski et al.): every face and every
// feature edge drawn in a colour that is its unique 32-bit ID. Plain data, read by the
// visibility and linking stages; id_rasterizer.h makes it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace inkline {

struct IdImage {
  static constexpr uint32_t kBackground = 0;
  int width = 0, height = 0;   // [ID px]
  double scale_x = 1.0;        // ID px per output px, horizontally
  double scale_y = 1.0;        // ID px per output px, vertically
  uint32_t n_faces = 0;        // IDs 1..n_faces are faces; n_faces + 1 + k is feature k
  std::vector<uint32_t> ids;   // row-major, row 0 at the top (image-space convention)
  /// When not empty, one entry per feature drawn: 1 when it has at least one pixel in ids
  /// (a rasterizer that can tell while the pixels are in its cache fills it; the
  /// visibility stage scans ids otherwise).
  std::vector<uint8_t> feature_shown;

  uint32_t at(int x, int y) const {
    return (x < 0 || y < 0 || x >= width || y >= height) ? kBackground
                                                          : ids[size_t(y) * size_t(width) + size_t(x)];
  }
  bool is_feature(uint32_t id) const { return id > n_faces; }
  uint32_t feature_index(uint32_t id) const { return id - n_faces - 1; }
};

}  // namespace inkline
