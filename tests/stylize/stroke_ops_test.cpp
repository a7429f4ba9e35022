// Unit tests of the per-vertex stroke operations (hybrid paper §6) with exact expectations.
#include "stylize/stroke_ops.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace inkline;

namespace {
constexpr double kEps = 1e-12;
}

TEST(ribs, straight_path_rib_is_half_width_and_perpendicular) {
  const std::vector<glm::dvec2> p = {{0, 0}, {10, 0}, {20, 0}, {30, 0}};
  const std::vector<glm::dvec2> r = ribs(p, {2.0, 2.0, 2.0, 2.0}, false, 2.0);  // width 4
  for (auto v : r) {
    EXPECT_NEAR(glm::length(v), 2.0, kEps);
    EXPECT_NEAR(v.x, 0.0, kEps);
  }
}

TEST(ribs, right_angle_miter_scale_is_sqrt2) {
  EXPECT_NEAR(miter_scale({1, 0}, {0, 1}, 2.0), std::sqrt(2.0), kEps);
  const std::vector<glm::dvec2> p = {{0, 0}, {10, 0}, {10, 10}};
  const std::vector<glm::dvec2> r = ribs(p, {1.0, 1.0, 1.0}, false, 2.0);
  EXPECT_NEAR(glm::length(r[1]), std::sqrt(2.0), kEps);
  // Both offset lines stay at distance 1 from the segments: the miter corner is (9, 1).
  EXPECT_NEAR(std::abs(r[1].x), 1.0, kEps);
  EXPECT_NEAR(std::abs(r[1].y), 1.0, kEps);
}

TEST(ribs, near_u_turn_is_capped_at_2) {
  const double a = glm::radians(179.0);
  const glm::dvec2 d_out(std::cos(a), std::sin(a));
  EXPECT_DOUBLE_EQ(miter_scale({1, 0}, d_out, 2.0), 2.0);
  EXPECT_DOUBLE_EQ(miter_scale({1, 0}, d_out, 3.0), 3.0);  // the cap is the limit given
  // 120-degree turn: 1 / cos(60) = 2 exactly at the cap; 100 degrees stays below.
  const double b = glm::radians(100.0);
  EXPECT_NEAR(miter_scale({1, 0}, {std::cos(b), std::sin(b)}, 2.0), 1.0 / std::cos(glm::radians(50.0)), kEps);
}

TEST(ribs, exact_u_turn_rib_points_on_past_the_turn) {
  // Defined: at an exact 180-degree turn the rib is the incoming direction, scaled by the cap.
  EXPECT_DOUBLE_EQ(miter_scale({1, 0}, {-1, 0}, 2.0), 2.0);
  const glm::dvec2 d = rib_direction({1, 0}, {-1, 0});
  EXPECT_EQ(d, glm::dvec2(1, 0));
  const std::vector<glm::dvec2> r = ribs({{0, 0}, {10, 0}, {0, 0.0}}, {1.0, 1.0, 1.0}, false, 2.0);
  EXPECT_NEAR(r[1].x, 2.0, kEps);
  EXPECT_NEAR(r[1].y, 0.0, kEps);
}

TEST(ribs, two_vertex_path_is_a_rectangle) {
  const std::vector<glm::dvec2> r = ribs({{1, 1}, {1, 5}}, {0.5, 0.5}, false, 2.0);
  // normal of (0, 1) is (-1, 0): both ribs equal, length half the width.
  EXPECT_NEAR(r[0].x, -0.5, kEps);
  EXPECT_NEAR(r[0].y, 0.0, kEps);
  EXPECT_EQ(r[0], r[1]);
}

TEST(ribs, closed_square_wraps_around) {
  const std::vector<glm::dvec2> p = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const std::vector<glm::dvec2> r = ribs(p, {1.0, 1.0, 1.0, 1.0}, true, 2.0);
  for (auto v : r) EXPECT_NEAR(glm::length(v), std::sqrt(2.0), kEps);
}

TEST(drop_repeated_points, zero_length_segments_are_dropped) {
  StrokeLine in{{{0, 0}, {0, 0}, {5, 0}, {5, 0}, {5, 5}}, {0.1, 0.2, 0.3, 0.4, 0.5}};
  const StrokeLine out = drop_repeated_points(in, false);
  ASSERT_EQ(out.points.size(), 3u);
  EXPECT_EQ(out.depth, (std::vector<double>{0.1, 0.3, 0.5}));
  // A closed line whose last point repeats the first loses it.
  const StrokeLine ring = drop_repeated_points({{{0, 0}, {4, 0}, {4, 4}, {0, 0}}, {0, 0, 0, 0}}, true);
  EXPECT_EQ(ring.points.size(), 3u);
  // All points the same: one point left (no stroke is made from it).
  EXPECT_EQ(drop_repeated_points({{{2, 2}, {2, 2}}, {0, 0}}, false).points.size(), 1u);
}

TEST(resample, spacing_at_most_max_and_shape_kept) {
  const StrokeLine in{{{0, 0}, {10, 0}, {10, 1}}, {0.0, 1.0, 1.0}};
  const StrokeLine out = resample(in, 2.5);
  ASSERT_EQ(out.points.size(), 4u + 1u + 1u);  // 10 px -> 4 parts, 1 px -> 1 part
  for (size_t i = 1; i < out.points.size(); ++i)
    EXPECT_LE(glm::length(out.points[i] - out.points[i - 1]), 2.5 + kEps);
  EXPECT_NEAR(out.points[2].x, 5.0, kEps);
  EXPECT_NEAR(out.points[2].y, 0.0, kEps);
  EXPECT_NEAR(out.depth[2], 0.5, kEps);
  EXPECT_EQ(out.points.back(), glm::dvec2(10, 1));
}

TEST(flare, one_at_first_zero_at_last) {
  EXPECT_DOUBLE_EQ(flare_factor(FlareMode::Forward, 0, 11), 1.0);
  EXPECT_DOUBLE_EQ(flare_factor(FlareMode::Forward, 10, 11), 0.0);
  EXPECT_NEAR(flare_factor(FlareMode::Forward, 5, 11), std::sqrt(0.75), kEps);
  EXPECT_DOUBLE_EQ(flare_factor(FlareMode::Symmetric, 0, 11), 0.0);
  EXPECT_DOUBLE_EQ(flare_factor(FlareMode::Symmetric, 10, 11), 0.0);
  EXPECT_DOUBLE_EQ(flare_factor(FlareMode::Symmetric, 5, 11), 1.0);
  EXPECT_DOUBLE_EQ(flare_factor(FlareMode::None, 10, 11), 1.0);
}

TEST(taper, inside_and_extend) {
  EXPECT_DOUBLE_EQ(taper_inside_factor(0.0, 8.0), 0.0);
  EXPECT_DOUBLE_EQ(taper_inside_factor(8.0, 8.0), 1.0);
  EXPECT_DOUBLE_EQ(taper_inside_factor(20.0, 8.0), 1.0);
  EXPECT_NEAR(taper_inside_factor(4.0, 8.0), std::sqrt(0.75), kEps);
  EXPECT_DOUBLE_EQ(taper_extend_factor(0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(taper_extend_factor(2.0, 2.0), 0.0);
  EXPECT_NEAR(taper_extend_factor(1.0, 2.0), std::sqrt(0.75), kEps);
}

TEST(depth_cue, front_and_back) {
  for (double S : {0.0, 0.3, 1.0}) {
    EXPECT_NEAR(depth_cue_factor(S, 0.2, 0.2, 0.9), 1.0 + S, kEps);
    EXPECT_NEAR(depth_cue_factor(S, 0.9, 0.2, 0.9), 1.0 - S, kEps);
    EXPECT_NEAR(depth_cue_factor(S, 0.55, 0.2, 0.9), 1.0, kEps);
  }
  EXPECT_DOUBLE_EQ(depth_cue_factor(1.0, 2.0, 0.2, 0.9), 0.0);  // beyond the back: max(0, .)
  EXPECT_DOUBLE_EQ(depth_cue_factor(0.5, 0.4, 0.4, 0.4), 1.0);  // z_max = z_min guarded
}

TEST(distance_cue, four_times_closer_doubles_width) {
  EXPECT_DOUBLE_EQ(distance_cue_factor(40.0, 10.0), 2.0);
  EXPECT_DOUBLE_EQ(distance_cue_factor(10.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(distance_cue_factor(0.0, 10.0), 1.0);
}
