// The dot-product predicates (dot_sign, projects_*): a static filter decides in double where
// the rounding cannot change the sign, CGAL's exact arithmetic elsewhere. Checked against
// CGAL::angle itself wherever the filter has the most to get wrong: right angles perturbed by
// an ulp, coordinates far from the origin, tiny and huge scales.
#include "geom/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace inkline::geom {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

int cgal_dot_sign(glm::dvec2 o, glm::dvec2 p, glm::dvec2 q) {
  switch (CGAL::angle(K::Point_2(p.x, p.y), K::Point_2(o.x, o.y), K::Point_2(q.x, q.y))) {
    case CGAL::ACUTE: return 1;
    case CGAL::OBTUSE: return -1;
    default: return 0;
  }
}

glm::dvec2 nudge(glm::dvec2 v, int ulps_x, int ulps_y) {
  for (int i = 0; i < std::abs(ulps_x); ++i) v.x = std::nextafter(v.x, ulps_x > 0 ? INFINITY : -INFINITY);
  for (int i = 0; i < std::abs(ulps_y); ++i) v.y = std::nextafter(v.y, ulps_y > 0 ? INFINITY : -INFINITY);
  return v;
}

TEST(predicates, dot_sign_is_exact_at_right_angles_an_ulp_off) {
  // o, p, q at a right angle (exactly, then each coordinate of q moved by up to 2 ulps), at
  // scales from 1e-300 to 1e300 and offsets that make the differences round.
  int zeros = 0, signs = 0;
  for (double scale : {1e-300, 1e-150, 1e-20, 1.0, 3.7, 512.0, 1e20, 1e150, 1e300})
    for (double offset : {0.0, 0.1, 1e3, 1e8})
      for (int dx = -2; dx <= 2; ++dx)
        for (int dy = -2; dy <= 2; ++dy) {
          const glm::dvec2 o = glm::dvec2(offset, -offset) * scale;
          const glm::dvec2 p = o + glm::dvec2(3.0, 1.0) * scale;
          const glm::dvec2 q = nudge(o + glm::dvec2(-1.0, 3.0) * scale, dx, dy);
          const int want = cgal_dot_sign(o, p, q);
          ASSERT_EQ(dot_sign(o, p, q), want) << "scale " << scale << " offset " << offset << " ulps " << dx << "," << dy;
          zeros += want == 0;
          signs += want != 0;
        }
  EXPECT_GT(zeros, 0);  // the set holds both kinds of case
  EXPECT_GT(signs, 0);
}

TEST(predicates, dot_sign_agrees_with_cgal_on_random_and_degenerate_points) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double s = std::ldexp(1.0, int(rng() % 200) - 100);
    glm::dvec2 o(u(rng) * s, u(rng) * s), p(u(rng) * s, u(rng) * s), q(u(rng) * s, u(rng) * s);
    if (i % 4 == 1) q = p;       // the two sides one vector
    if (i % 4 == 2) q = o;       // a zero vector: exactly 0
    if (i % 4 == 3) q = 2.0 * o - p;  // opposite sides, rounded
    ASSERT_EQ(dot_sign(o, p, q), cgal_dot_sign(o, p, q)) << i;
  }
}

TEST(predicates, projection_inside_a_segment_at_and_beyond_its_ends) {
  const glm::dvec2 a(0.1, 0.2), b(7.3, 5.9);
  EXPECT_TRUE(projects_strictly_inside((a + b) * 0.5 + glm::dvec2(-3.0, 4.0), a, b));
  EXPECT_FALSE(projects_strictly_inside(a, a, b));  // at an end: not strictly inside
  EXPECT_TRUE(projects_inside_closed(a, a, b));      // but inside the closed segment
  EXPECT_FALSE(projects_inside_closed(b + (b - a) * 1e-12, a, b));
  EXPECT_FALSE(projects_strictly_inside(a, b, b));   // a point segment has no inside
  // Huge coordinates, where the products overflow: CGAL decides.
  const glm::dvec2 h(1e300, 1e300);
  EXPECT_TRUE(projects_inside_closed(glm::dvec2(0.0), -h, h));
}

}  // namespace
}  // namespace inkline::geom
