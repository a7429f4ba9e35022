#include "link/path_stats.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"

using namespace inkline;

namespace {

Path path(std::vector<glm::dvec2> pts, bool closed = false) {
  Path p;
  p.points = std::move(pts);
  p.depth.assign(p.points.size(), 0.0);
  p.closed = closed;
  return p;
}

}  // namespace

TEST(path_stats, lengths_median_and_max) {
  const auto st = path_stats({path({{0, 0}, {3, 4}}), path({{0, 0}, {10, 0}, {10, 10}}),
                              path({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true)});
  EXPECT_EQ(st.paths, 3u);
  EXPECT_EQ(st.closed_paths, 1u);
  EXPECT_DOUBLE_EQ(st.median_length_px, 5.0);  // lengths 5, 20, 4
  EXPECT_DOUBLE_EQ(st.max_length_px, 20.0);
  EXPECT_EQ(path_stats({}).median_length_px, 0.0);
}

// A reversal sharper than 90° within 2 px counts; a wide corner or one spread over a longer
// stretch does not.
TEST(path_stats, zigzags) {
  // Back 1 px, then on: both turns lie within 2 px, one zig-zag.
  EXPECT_EQ(count_zigzags(path({{0, 0}, {10, 0}, {9, 0.5}, {20, 1}})), 1u);
  EXPECT_EQ(count_zigzags(path({{0, 0}, {10, 0}, {9, 0.5}, {20, 1}, {19, 1.5}, {30, 2}})), 2u);
  EXPECT_EQ(count_zigzags(path({{0, 0}, {10, 0}, {10, 10}})), 0u);          // 90° exactly
  EXPECT_EQ(count_zigzags(path({{0, 0}, {10, 0}, {5, 1}})), 1u);           // a spike
  // A U-turn made of two 60° turns 5 px apart: more than 2 px between them.
  EXPECT_EQ(count_zigzags(path({{0, 0}, {10, 0}, {12.5, 4.33}, {10, 8.66}, {0, 8.66}})), 0u);
  // The same U-turn within 1 px: one reversal.
  EXPECT_EQ(count_zigzags(path({{0, 0}, {10, 0}, {10.5, 0.866}, {10, 1.732}, {0, 1.732}})), 1u);
  // A circle has none; a square's 90° corners are not sharper than 90° — unless two of them
  // lie within 2 px (a 1 px square turns back within 1 px: reversals).
  std::vector<glm::dvec2> circle;
  for (int i = 0; i < 64; ++i) circle.push_back({50 * std::cos(i * kPi / 32), 50 * std::sin(i * kPi / 32)});
  EXPECT_EQ(count_zigzags(path(circle, true)), 0u);
  EXPECT_EQ(count_zigzags(path({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true)), 0u);
  EXPECT_GE(count_zigzags(path({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true)), 1u);
}
