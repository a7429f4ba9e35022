// Hidden paths: chained as found, less what falls on a visible line on paper.
#include "link/hidden_paths.h"

#include <gtest/gtest.h>

#include "core/tolerances.h"

namespace inkline {
namespace {

Segment seg(glm::dvec2 a, glm::dvec2 b) {
  Segment s;
  s.a = a, s.b = b;
  s.ta = 0.25, s.tb = 0.75;  // not at a vertex: ends join where they are equal
  s.edge = 0;
  s.kind = EdgeKind::Crease;
  return s;
}

Path visible(std::vector<glm::dvec2> p, bool closed = false) {
  Path v;
  v.points = std::move(p);
  v.depth.assign(v.points.size(), 0.0);
  v.closed = closed;
  return v;
}

double length(const Path& p) {
  double L = 0.0;
  for (size_t i = 0; i + 1 < p.points.size(); ++i) L += glm::length(p.points[i + 1] - p.points[i]);
  if (p.closed) L += glm::length(p.points.front() - p.points.back());
  return L;
}

TEST(capsule_interval, crossing_parallel_and_past_the_end) {
  double lo, hi;
  // Across the middle of a segment: 2 r of a 10 px piece.
  ASSERT_TRUE(capsule_interval({0, -5}, {0, 5}, {-3, 0}, {3, 0}, 0.5, lo, hi));
  EXPECT_NEAR(lo, 0.45, 1e-12);
  EXPECT_NEAR(hi, 0.55, 1e-12);
  // Alongside within r: all of it; beyond r: none.
  ASSERT_TRUE(capsule_interval({0, 0.3}, {4, 0.3}, {-1, 0}, {5, 0}, 0.5, lo, hi));
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 1.0);
  EXPECT_FALSE(capsule_interval({0, 0.6}, {4, 0.6}, {-1, 0}, {5, 0}, 0.5, lo, hi));
  // Past the end: the round cap.
  ASSERT_TRUE(capsule_interval({5.3, -5}, {5.3, 5}, {0, 0}, {5, 0}, 0.5, lo, hi));
  EXPECT_NEAR(hi - lo, 2 * 0.4 / 10, 1e-12);
  // A zero-length visible segment is a disk; a zero-length piece meets nothing.
  EXPECT_TRUE(capsule_interval({-1, 0}, {1, 0}, {0, 0.2}, {0, 0.2}, 0.5, lo, hi));
  EXPECT_FALSE(capsule_interval({0, 0}, {0, 0}, {-1, 0}, {1, 0}, 0.5, lo, hi));
}

// A hidden line under a visible one is left out whole and counted.
TEST(hidden_paths, under_a_visible_line_is_dropped) {
  const MeshGeometry g;
  const HiddenPaths h = hidden_paths({seg({10, 10}, {50, 10.2})}, g, {visible({{0, 10}, {60, 10}})});
  EXPECT_TRUE(h.paths.empty());
  EXPECT_NEAR(h.dropped_on_visible_px, glm::length(glm::dvec2(40, 0.2)), 1e-9);
  EXPECT_EQ(h.length_px, 0.0);
}

// A visible line crossing it at right angles cuts it in two, r from the crossing each way.
TEST(hidden_paths, a_crossing_cuts_it) {
  const MeshGeometry g;
  const HiddenPaths h = hidden_paths({seg({0, 0}, {20, 0}), seg({20, 0}, {40, 0})}, g,
                                     {visible({{30, -10}, {30, 10}})});
  ASSERT_EQ(h.paths.size(), 2u);
  EXPECT_NEAR(length(h.paths[0]) + length(h.paths[1]), 40 - 2 * tol::kHiddenOnVisiblePx, 1e-9);
  EXPECT_NEAR(h.dropped_on_visible_px, 2 * tol::kHiddenOnVisiblePx, 1e-9);
  EXPECT_EQ(h.paths[0].points.size(), 3u);  // chained through the shared point
  EXPECT_EQ(h.paths[0].kind, EdgeKind::Crease);
}

// A closed loop away from every visible line stays one closed path; cut once, it becomes
// one open path from the cut round to it; pieces left under 1 px are dropped.
TEST(hidden_paths, closed_loops) {
  const MeshGeometry g;
  const std::vector<Segment> square = {seg({0, 0}, {10, 0}), seg({10, 0}, {10, 10}), seg({10, 10}, {0, 10}),
                                       seg({0, 10}, {0, 0})};
  HiddenPaths h = hidden_paths(square, g, {visible({{100, 100}, {120, 100}})});
  ASSERT_EQ(h.paths.size(), 1u);
  EXPECT_TRUE(h.paths[0].closed);
  EXPECT_NEAR(h.length_px, 40.0, 1e-9);

  h = hidden_paths(square, g, {visible({{5, -3}, {5, 3}})});
  ASSERT_EQ(h.paths.size(), 1u);
  EXPECT_FALSE(h.paths[0].closed);
  EXPECT_NEAR(length(h.paths[0]), 39.0, 1e-9);
  EXPECT_EQ(h.paths[0].points.front(), glm::dvec2(5.5, 0));
  EXPECT_EQ(h.paths[0].points.back(), glm::dvec2(4.5, 0));

  h = hidden_paths({seg({0, 0}, {1.6, 0})}, g, {visible({{1.2, -3}, {1.2, 3}})});
  EXPECT_TRUE(h.paths.empty());  // 0.7 px and 0 px left: too short
  EXPECT_NEAR(h.dropped_on_visible_px, 1.6, 1e-9);
}

// Deterministic, and no visible lines at all keeps everything.
TEST(hidden_paths, no_visible_lines) {
  const MeshGeometry g;
  const HiddenPaths h = hidden_paths({seg({0, 0}, {5, 5})}, g, {});
  ASSERT_EQ(h.paths.size(), 1u);
  EXPECT_EQ(h.paths[0].points, (std::vector<glm::dvec2>{{0, 0}, {5, 5}}));
  EXPECT_EQ(h.paths[0].depth.size(), 2u);
}

}  // namespace
}  // namespace inkline
