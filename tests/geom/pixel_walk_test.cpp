#include "geom/pixel_walk.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace inkline;

namespace {

std::vector<std::pair<int, int>> walk(glm::dvec2 a, glm::dvec2 b) {
  std::vector<std::pair<int, int>> out;
  geom::walk_pixels(a, b, [&](int x, int y) { out.emplace_back(x, y); });
  return out;
}

}  // namespace

// Horizontal, vertical, a point, and the 45° probe that point samples stepped over.
TEST(pixel_walk, simple_cases) {
  using P = std::vector<std::pair<int, int>>;
  EXPECT_EQ(walk({0.5, 0.5}, {3.5, 0.5}), (P{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(walk({0.5, 2.5}, {0.5, -0.5}), (P{{0, 2}, {0, 1}, {0, 0}, {0, -1}}));
  EXPECT_EQ(walk({-1.5, 7.2}, {-1.5, 7.2}), (P{{-2, 7}}));
  // From (2.9, 0.1) to (0.1, 2.9): 4-connected, 5 pixels, (1, 1) among them.
  const P d = walk({2.9, 0.1}, {0.1, 2.9});
  EXPECT_EQ(d.size(), 5u);
  EXPECT_NE(std::find(d.begin(), d.end(), std::make_pair(1, 1)), d.end());
}

// Seeded: every point sampled densely along a segment lies in a visited pixel, the walk is
// 4-connected, from a's pixel to b's, and visits exactly 1 + |dx| + |dy| pixels.
TEST(pixel_walk, covers_dense_samples) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> c(-20, 20);
  for (int trial = 0; trial < 500; ++trial) {
    const glm::dvec2 a(c(rng), c(rng)), b(c(rng), c(rng));
    const auto w = walk(a, b);
    ASSERT_FALSE(w.empty());
    EXPECT_EQ(w.front(), std::make_pair(int(std::floor(a.x)), int(std::floor(a.y))));
    EXPECT_EQ(w.back(), std::make_pair(int(std::floor(b.x)), int(std::floor(b.y))));
    EXPECT_EQ(w.size(), size_t(1 + std::abs(w.back().first - w.front().first) +
                               std::abs(w.back().second - w.front().second)));
    for (size_t i = 1; i < w.size(); ++i)
      EXPECT_EQ(std::abs(w[i].first - w[i - 1].first) + std::abs(w[i].second - w[i - 1].second), 1);
    const std::set<std::pair<int, int>> seen(w.begin(), w.end());
    for (int k = 0; k <= 2000; ++k) {
      const glm::dvec2 p = a + (b - a) * (k / 2000.0);
      const std::pair<int, int> px(int(std::floor(p.x)), int(std::floor(p.y)));
      // A sample exactly on a corner may fall in a pixel the walk only touched.
      if (std::fabs(p.x - std::round(p.x)) < 1e-9 && std::fabs(p.y - std::round(p.y)) < 1e-9) continue;
      EXPECT_TRUE(seen.count(px)) << "trial " << trial << " sample " << k;
    }
  }
}
