// The shared math: angle conversions agree with glm, distances and Bézier points are exact
// where they can be, and SplitMix64 gives its published sequence.
#include "core/math.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "core/random.h"

using namespace inkline;

TEST(math, pi_and_angles) {
  EXPECT_EQ(kPi, glm::pi<double>());
  for (double deg : {0.0, 1.0, 35.0, 45.0, 60.0, 90.0, 123.456, -30.0})
    EXPECT_EQ(radians(deg), glm::radians(deg)) << deg;  // the same double
  EXPECT_DOUBLE_EQ(degrees(kPi / 4), 45.0);
  EXPECT_DOUBLE_EQ(degrees(radians(17.0)), 17.0);
}

TEST(math, distance_to_segment) {
  const glm::dvec2 a(0, 0), b(10, 0);
  EXPECT_EQ(distance_to_segment({5, 3}, a, b), 3.0);     // beside it
  EXPECT_EQ(distance_to_segment({-3, 4}, a, b), 5.0);    // beyond an end: to the end
  EXPECT_EQ(distance_to_segment({13, -4}, a, b), 5.0);
  EXPECT_EQ(distance_to_segment({2, 0}, a, b), 0.0);     // on it
  EXPECT_EQ(distance_to_segment({3, 4}, a, a), 5.0);     // zero length: to the point
  EXPECT_EQ(nearest_on_segment({3, 4}, a, a), 0.0);
  EXPECT_EQ(nearest_on_segment({25, 1}, a, b), 1.0);
}

TEST(math, cubic_point) {
  const glm::dvec2 p0(0, 0), p1(0, 3), p2(3, 3), p3(3, 0);
  EXPECT_EQ(cubic_point(p0, p1, p2, p3, 0.0), p0);
  EXPECT_EQ(cubic_point(p0, p1, p2, p3, 1.0), p3);
  EXPECT_EQ(cubic_point(p0, p1, p2, p3, 0.5), glm::dvec2(1.5, 2.25));
  // A straight cubic with evenly spaced handles is the line, linearly parameterized.
  const glm::dvec2 q = cubic_point({0, 0}, {1, 1}, {2, 2}, {3, 3}, 0.25);
  EXPECT_DOUBLE_EQ(q.x, 0.75);
  EXPECT_DOUBLE_EQ(q.y, 0.75);
}

TEST(random, splitmix64_is_the_reference_sequence) {
  // The first outputs of the reference implementation (Vigna's splitmix64.c) seeded with 0.
  SplitMix64 r(0);
  EXPECT_EQ(r.next(), 0xe220a8397b1dcdafull);
  EXPECT_EQ(r.next(), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(r.next(), 0x06c45d188009454full);
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafull);
  SplitMix64 u(12345);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform01(), y = u.uniform_pm1();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    ASSERT_GE(y, -1.0);
    ASSERT_LT(y, 1.0);
  }
}
