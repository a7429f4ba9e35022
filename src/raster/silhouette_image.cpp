#include "raster/silhouette_image.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace inkline {
void mark_segment(SilhouetteImage& img, glm::dvec2 a, glm::dvec2 b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return;
  for_each_supercover_pixel(a, b, img.width, img.height, [&](int i, int j) {
    if (i >= 0 && j >= 0 && i < img.width && j < img.height)
      img.line[size_t(j) * size_t(img.width) + size_t(i)] = 1;
    return true;
  });
}

std::vector<glm::dvec2> stroke_polyline(const Stroke& s, int pieces) {
  std::vector<glm::dvec2> out;
  if (s.points.empty()) return out;
  out.push_back(s.points[0]);
  if (s.cubic) {
    for (size_t i = 0; i + 3 < s.points.size(); i += 3) {
      const glm::dvec2 p0 = s.points[i], p1 = s.points[i + 1], p2 = s.points[i + 2], p3 = s.points[i + 3];
      for (int k = 1; k <= pieces; ++k) out.push_back(cubic_point(p0, p1, p2, p3, double(k) / pieces));
    }
  } else {
    out.insert(out.end(), s.points.begin() + 1, s.points.end());
  }
  if (s.closed) out.push_back(s.points[0]);
  return out;
}

SilhouetteImage silhouette_image(const std::vector<Stroke>& lines, int width, int height) {
  SilhouetteImage img;
  img.width = width;
  img.height = height;
  img.line.assign(size_t(width) * size_t(height), 0);
  for (const Stroke& s : lines) {
    const std::vector<glm::dvec2> pl = stroke_polyline(s);
    if (pl.size() == 1) mark_segment(img, pl[0], pl[0]);
    for (size_t i = 1; i < pl.size(); ++i) mark_segment(img, pl[i - 1], pl[i]);
  }
  return img;
}

}  // namespace inkline
