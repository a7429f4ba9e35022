#include "link/fit_beziers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/math.h"

using namespace inkline;

namespace {

glm::dvec2 bez(const glm::dvec2* c, double t) {
  const double s = 1 - t;
  return c[0] * (s * s * s) + c[1] * (3 * s * s * t) + c[2] * (3 * s * t * t) + c[3] * (t * t * t);
}

double dist_to_polyline(glm::dvec2 p, const std::vector<glm::dvec2>& pl, bool closed) {
  double best = INFINITY;
  const size_t n = pl.size(), m = closed ? n : n - 1;
  for (size_t i = 0; i < m; ++i) {
    const glm::dvec2 a = pl[i], d = pl[(i + 1) % n] - a;
    const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    best = std::min(best, glm::length(a + d * t - p));
  }
  return best;
}

// Largest distance of the fitted curve (sampled densely) from the polyline.
double curve_error(const std::vector<glm::dvec2>& c, const std::vector<glm::dvec2>& pl, bool closed) {
  double worst = 0;
  for (size_t i = 0; i + 3 < c.size(); i += 3)
    for (int k = 0; k <= 200; ++k) worst = std::max(worst, dist_to_polyline(bez(&c[i], k / 200.0), pl, closed));
  return worst;
}

}  // namespace

// Seeded noisy polylines: the curve stays within the bound, and needs far fewer pieces.
TEST(fit_beziers, stays_within_the_bound) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.3);
  for (double err : {0.25, 0.5, 1.0}) {
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<glm::dvec2> pl;
      for (int i = 0; i < 120; ++i) {
        const double a = i * 0.05;
        pl.push_back({100 + 60 * std::cos(a) + noise(rng), 100 + 40 * std::sin(1.3 * a) + noise(rng)});
      }
      FitOptions opt;
      opt.max_error_px = err;
      const auto c = fit_beziers(pl, false, opt);
      ASSERT_EQ(c.size() % 3, 1u);
      EXPECT_EQ(c.front(), pl.front());
      EXPECT_EQ(c.back(), pl.back());
      EXPECT_LE(curve_error(c, pl, false), err * 1.02);
      if (err >= 0.5) {
        EXPECT_LT((c.size() - 1) / 3, pl.size() / 2);  // noise 0.3 px: 0.25 needs many
      }
    }
  }
}

// A closed circle polygon gives a closed chain (last point = first) within the bound; a
// square keeps its corners; two points give the straight segment.
TEST(fit_beziers, closed_corners_and_degenerate_input) {
  std::vector<glm::dvec2> circle;
  for (int i = 0; i < 90; ++i) circle.push_back({50 * std::cos(i * kPi / 45), 50 * std::sin(i * kPi / 45)});
  const auto c = fit_beziers(circle, true, {0.5, 60});
  EXPECT_EQ(c.front(), c.back());
  EXPECT_LE(curve_error(c, circle, true), 0.51);
  EXPECT_LE((c.size() - 1) / 3, 12u);

  const std::vector<glm::dvec2> square = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const auto s = fit_beziers(square, true, {0.5, 60});
  for (glm::dvec2 corner : square) EXPECT_NE(std::find(s.begin(), s.end(), corner), s.end());
  EXPECT_LE(curve_error(s, square, true), 1e-9);

  const auto line = fit_beziers({{0, 0}, {3, 0}, {3, 0}}, false);
  ASSERT_EQ(line.size(), 4u);
  EXPECT_EQ(line[1], glm::dvec2(1, 0));
  EXPECT_TRUE(fit_beziers({{1, 1}, {1, 1}}, false).size() == 1u);
}
