// Bourdev §5's operations on phases, at the period's boundaries and at diff = ±P/2.
#include "particles/phase.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace inkline;

TEST(phase, norm_is_in_zero_to_period) {
  const double P = 16.0;
  EXPECT_DOUBLE_EQ(phase::norm(0.0, P), 0.0);
  EXPECT_DOUBLE_EQ(phase::norm(16.0, P), 0.0);  // the period itself is 0
  EXPECT_DOUBLE_EQ(phase::norm(-16.0, P), 0.0);
  EXPECT_DOUBLE_EQ(phase::norm(17.5, P), 1.5);
  EXPECT_DOUBLE_EQ(phase::norm(-1.0, P), 15.0);
  EXPECT_DOUBLE_EQ(phase::norm(-33.0, P), 15.0);
  // Just below a multiple of P: floor gives the multiple below, h − that rounds to P: 0.
  const double just_below = -1e-17;
  EXPECT_GE(phase::norm(just_below, P), 0.0);
  EXPECT_LT(phase::norm(just_below, P), P);
  for (double h = -100.0; h < 100.0; h += 0.37) {
    const double n = phase::norm(h, P);
    EXPECT_GE(n, 0.0);
    EXPECT_LT(n, P);
    EXPECT_NEAR(std::remainder(n - h, P), 0.0, 1e-9);
  }
}

TEST(phase, diff_is_the_shortest_way_in_minus_half_to_half) {
  const double P = 16.0;
  EXPECT_DOUBLE_EQ(phase::diff(1.0, 3.0, P), 2.0);
  EXPECT_DOUBLE_EQ(phase::diff(3.0, 1.0, P), -2.0);
  EXPECT_DOUBLE_EQ(phase::diff(15.0, 1.0, P), 2.0);   // across the period's end
  EXPECT_DOUBLE_EQ(phase::diff(1.0, 15.0, P), -2.0);
  // At exactly half a period the result is −P/2 both ways: diff ∈ [−P/2, P/2).
  EXPECT_DOUBLE_EQ(phase::diff(0.0, 8.0, P), -8.0);
  EXPECT_DOUBLE_EQ(phase::diff(8.0, 0.0, P), -8.0);
  EXPECT_DOUBLE_EQ(phase::diff(4.0, 12.0, P), -8.0);
  // Just inside half a period.
  EXPECT_DOUBLE_EQ(phase::diff(0.0, 7.5, P), 7.5);
  EXPECT_DOUBLE_EQ(phase::diff(0.0, 8.5, P), -7.5);
  for (double a = 0.0; a < P; a += 0.7)
    for (double b = 0.0; b < P; b += 0.9) {
      const double d = phase::diff(a, b, P);
      EXPECT_GE(d, -P / 2);
      EXPECT_LT(d, P / 2);
      EXPECT_NEAR(phase::norm(a + d, P), b, 1e-12);
    }
}

TEST(phase, weighted_average_follows_the_shorter_arc) {
  const double P = 16.0;
  EXPECT_DOUBLE_EQ(phase::avg(2.0, 1.0, 4.0, 1.0, P), 3.0);
  EXPECT_DOUBLE_EQ(phase::avg(2.0, 3.0, 6.0, 1.0, P), 3.0);
  EXPECT_DOUBLE_EQ(phase::avg(15.0, 1.0, 1.0, 1.0, P), 0.0);  // across the end: not 8
  EXPECT_DOUBLE_EQ(phase::avg(14.0, 1.0, 0.0, 1.0, P), 15.0);
  EXPECT_DOUBLE_EQ(phase::avg(2.0, 1.0, 4.0, 0.0, P), 2.0);   // zero weight: no pull
  EXPECT_DOUBLE_EQ(phase::avg(18.0, 0.0, 4.0, 0.0, P), 2.0);  // no weight at all: norm(h0)
  // Half a period apart: diff = −P/2, so the average goes backwards from h0.
  EXPECT_DOUBLE_EQ(phase::avg(0.0, 1.0, 8.0, 1.0, P), 12.0);
}

TEST(phase, average_of_many_is_the_running_average) {
  const double P = 16.0;
  EXPECT_DOUBLE_EQ(phase::avg(std::vector<phase::Weighted>{}, P), 0.0);
  EXPECT_DOUBLE_EQ(phase::avg({{5.0, 1.0}}, P), 5.0);
  EXPECT_DOUBLE_EQ(phase::avg({{1.0, 1.0}, {2.0, 1.0}, {3.0, 1.0}}, P), 2.0);
  EXPECT_DOUBLE_EQ(phase::avg({{15.0, 1.0}, {1.0, 1.0}, {0.0, 2.0}}, P), 0.0);
  // Within a half period the running average is the exact weighted mean.
  EXPECT_NEAR(phase::avg({{2.0, 1.0}, {4.0, 2.0}, {7.0, 1.0}}, P), (2.0 + 8.0 + 7.0) / 4.0, 1e-12);
}

TEST(phase, pdist_is_the_distance_nearest_the_arc_length) {
  const double P = 16.0;
  EXPECT_DOUBLE_EQ(phase::pdist(0.0, 10.0, 10.0, P), 10.0);  // a non-stretching stroke
  EXPECT_DOUBLE_EQ(phase::pdist(0.0, 11.0, 10.0, P), 11.0);  // stretched by 1
  EXPECT_DOUBLE_EQ(phase::pdist(0.0, 9.0, 10.0, P), 9.0);
  EXPECT_DOUBLE_EQ(phase::pdist(3.0, 3.0, 32.0, P), 32.0);   // two whole periods
  EXPECT_DOUBLE_EQ(phase::pdist(3.0, 5.0, 32.0, P), 34.0);
  EXPECT_DOUBLE_EQ(phase::pdist(0.0, 8.0, 0.0, P), -8.0);    // at diff = −P/2
  for (double d = 0.0; d < 50.0; d += 1.3) {
    const double r = phase::pdist(2.0, 7.0, d, P);
    EXPECT_LE(std::abs(r - d), P / 2);
    EXPECT_NEAR(phase::norm(2.0 + r, P), 7.0, 1e-9);
  }
}
