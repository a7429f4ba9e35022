#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster/silhouette_image.h"

namespace inkline {
namespace {

SilhouetteImage blank(int w, int h) {
  SilhouetteImage img;
  img.width = w, img.height = h;
  img.line.assign(size_t(w) * h, 0);
  return img;
}

TEST(silhouette_image, supercover_contains_every_point_of_the_segment) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 40.0);
  for (int trial = 0; trial < 200; ++trial) {
    SilhouetteImage img = blank(40, 40);
    const glm::dvec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    mark_segment(img, a, b);
    for (int k = 0; k <= 2000; ++k) {
      const glm::dvec2 q = a + (b - a) * (k / 2000.0);
      ASSERT_TRUE(img.at(int(std::floor(q.x)), int(std::floor(q.y))));
    }
  }
}

TEST(silhouette_image, diagonal_through_corners_marks_both_neighbours) {
  SilhouetteImage img = blank(4, 4);
  mark_segment(img, {0.0, 0.0}, {4.0, 4.0});
  EXPECT_TRUE(img.at(1, 0));  // the squares meeting the segment at a corner point
  EXPECT_TRUE(img.at(0, 1));
  EXPECT_FALSE(img.at(3, 0));
  EXPECT_TRUE(img.at(-1, 2));  // outside counts as a line
}

TEST(silhouette_image, cubic_strokes_are_flattened) {
  Stroke s;
  s.cubic = true;
  s.points = {{2, 10}, {2, 2}, {18, 2}, {18, 10}};
  const SilhouetteImage img = silhouette_image({s}, 20, 20);
  EXPECT_TRUE(img.at(10, 4));   // the arch's top (y = 4 at t = 1/2)
  EXPECT_FALSE(img.at(10, 9));
}

}  // namespace
}  // namespace inkline
