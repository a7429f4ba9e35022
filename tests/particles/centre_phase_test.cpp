// The pattern's centres held where the frame before drew them (particles/centre_phase.h).
#include "particles/centre_phase.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace inkline;

namespace {

const PeriodOf kPeriod16 = [](uint32_t, EdgeKind) { return 16.0; };
const PeriodOf kHalf4 = [](uint32_t, EdgeKind) { return 4.0; };  // the dashed preset's half dash

// A straight path along y from x0 to x1 with the phase x + offset (the pattern's own pace).
Path straight(double x0, double x1, double y, double offset) {
  Path p;
  p.points = {{x0, y}, {(x0 + x1) * 0.5, y}, {x1, y}};
  p.depth = {0.0, 0.0, 0.0};
  p.kind = EdgeKind::Silhouette;
  p.phase = {x0 + offset, (x0 + x1) * 0.5 + offset, x1 + offset};
  return p;
}

std::vector<double> centre_xs(const Path& p) {
  std::vector<double> xs;
  for (const PatternCentre& c : pattern_centres(p, 16.0)) xs.push_back(c.p.x);
  return xs;
}

void expect_same(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9) << i;
}

// The phase at arc length x of a path along the x axis, linear between its vertices.
double phase_at(const Path& p, double x) {
  for (size_t i = 1; i < p.points.size(); ++i)
    if (p.points[i].x >= x) {
      const double t = (x - p.points[i - 1].x) / (p.points[i].x - p.points[i - 1].x);
      return p.phase[i - 1] + (p.phase[i] - p.phase[i - 1]) * t;
    }
  return p.phase.back();
}

}  // namespace

TEST(centre_phase, pattern_centres_are_where_the_phase_is_a_whole_number_of_periods) {
  const Path p = straight(0, 100, 0, 3);  // phase 16 at x = 13, then every 16 px
  const std::vector<PatternCentre> cs = pattern_centres(p, 16.0);
  ASSERT_EQ(cs.size(), 6u);
  for (size_t i = 0; i < cs.size(); ++i) {
    EXPECT_NEAR(cs[i].p.x, 13.0 + 16.0 * double(i), 1e-9);
    EXPECT_DOUBLE_EQ(cs[i].dir.x, 1.0);
  }
  // A closed ring counts its return once: 160 px of phase, 10 centres.
  Path ring;
  ring.points = {{0, 0}, {40, 0}, {40, 40}, {0, 40}};
  ring.closed = true;
  ring.phase = {0, 40, 80, 120, 160};
  EXPECT_EQ(pattern_centres(ring, 16.0).size(), 10u);
  EXPECT_TRUE(pattern_centres(ring, 0.0).empty());
}

TEST(centre_phase, centres_stay_where_they_were_drawn_when_the_line_moves_across) {
  const std::vector<Path> before = {straight(0, 100, 0, 3)};
  std::vector<Path> now = {straight(0, 100, 1.5, 0)};  // 1.5 px across, another phase
  const CentrePhaseStats st = centre_phase(now, before, kPeriod16, kHalf4, {});
  EXPECT_EQ(st.carried, 6u);
  EXPECT_EQ(st.inserted, 0u);
  expect_same(centre_xs(now[0]), centre_xs(before[0]));
  // Drawn 2.5 px across (beyond P/8), nothing is held: the path keeps its phase.
  std::vector<Path> far = {straight(0, 100, 2.5, 0)};
  EXPECT_EQ(centre_phase(far, before, kPeriod16, kHalf4, {}).carried, 0u);
  EXPECT_DOUBLE_EQ(far[0].phase.front(), 0.0);
}

TEST(centre_phase, the_dashes_keep_their_length_and_the_gaps_take_up_the_spacing) {
  // The frame before drew centres at 13 and 61 (a gap of 3 periods), then 77 and 93.
  Path before;
  before.points = {{0, 0}, {13, 0}, {61, 0}, {100, 0}};
  before.depth = {0, 0, 0, 0};
  before.phase = {3, 16, 32, 71};
  std::vector<Path> now = {straight(0, 100, 0, 0)};
  const CentrePhaseStats st = centre_phase(now, {before}, kPeriod16, kHalf4, {});
  EXPECT_EQ(st.carried, 4u);
  EXPECT_EQ(st.inserted, 2u);  // the gap of 48 px as three of 16
  const std::vector<double> xs = centre_xs(now[0]);
  const std::vector<double> want = {13, 29, 45, 61, 77, 93};
  ASSERT_EQ(xs.size(), want.size());
  for (size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(xs[i], want[i], 1e-9);
  // Within half a dash of every centre the phase runs at the pattern's pace.
  for (double c : xs) {
    EXPECT_NEAR(phase_at(now[0], c + 4.0) - phase_at(now[0], c), 4.0, 1e-9);
    EXPECT_NEAR(phase_at(now[0], c) - phase_at(now[0], c - 4.0), 4.0, 1e-9);
  }
  EXPECT_EQ(now[0].depth.size(), now[0].points.size());
}

TEST(centre_phase, crowded_centres_keep_the_nearer_and_stay_three_quarters_of_a_period_apart) {
  // Two former lines, 0.4 and 1.0 px away, with centres 6 px apart along x.
  const std::vector<Path> before = {straight(0, 100, 0.4, 3), straight(0, 100, -1.0, -3)};
  std::vector<Path> now = {straight(0, 100, 0, 0)};
  centre_phase(now, before, kPeriod16, kHalf4, {});
  const std::vector<double> xs = centre_xs(now[0]);
  expect_same(xs, centre_xs(before[0]));  // the nearer line's centres win
  for (size_t i = 1; i < xs.size(); ++i) EXPECT_GE(xs[i] - xs[i - 1], 12.0);
}

TEST(centre_phase, where_two_former_patterns_meet_too_close_the_path_is_cut_between_them) {
  // The frame before drew two paths end to end, their dashes centred at 45 and 53: 8 px apart.
  const std::vector<Path> before = {straight(0, 50, 0, 3), straight(50, 100, 0, -5)};
  std::vector<Path> now = {straight(0, 100, 0.5, 0)};  // one path now
  const CentrePhaseStats st = centre_phase(now, before, kPeriod16, kHalf4, {});
  EXPECT_EQ(st.cut_paths, 1u);
  ASSERT_EQ(now.size(), 2u);  // cut at 49, in order, each with the pattern drawn on it
  EXPECT_NEAR(now[0].points.back().x, 49.0, 1e-9);
  EXPECT_NEAR(now[1].points.front().x, 49.0, 1e-9);
  expect_same(centre_xs(now[0]), centre_xs(before[0]));
  expect_same(centre_xs(now[1]), centre_xs(before[1]));
  // As close as P/8, the two are one dash: the nearer is kept, the path not cut.
  const std::vector<Path> close = {straight(0, 50, 0.2, 3), straight(46, 100, -0.6, 2)};  // 45 and 46
  std::vector<Path> one = {straight(0, 100, 0, 0)};
  EXPECT_EQ(centre_phase(one, close, kPeriod16, kHalf4, {}).cut_paths, 0u);
  ASSERT_EQ(one.size(), 1u);
  const std::vector<double> xs = centre_xs(one[0]);
  EXPECT_EQ(std::count_if(xs.begin(), xs.end(), [](double x) { return std::abs(x - 45.5) < 1.0; }), 1);
}

TEST(centre_phase, a_centre_its_line_ended_short_of_is_held_at_the_end) {
  const std::vector<Path> before = {straight(0, 100, 0, 3)};  // last centre at 93
  std::vector<Path> now = {straight(0, 92, 0, 0)};  // the end came back by 8 px: 1 px short of it
  centre_phase(now, before, kPeriod16, kHalf4, {});
  const std::vector<double> xs = centre_xs(now[0]);
  ASSERT_EQ(xs.size(), 6u);
  EXPECT_NEAR(xs.back(), 92.0 - 0.05, 1e-9);  // just inside, so that the file shows it
}

TEST(centre_phase, a_line_no_centre_reached_runs_on_the_pattern_it_meets_at_its_end) {
  const std::vector<Path> before = {straight(0, 50, 0, 3)};  // centres at 13, 29, 45
  std::vector<Path> now = {straight(0, 50, 0, 0), straight(50.5, 56, 0, 0)};
  const CentrePhaseStats st = centre_phase(now, before, kPeriod16, kHalf4, {});
  EXPECT_EQ(st.joined, 1u);
  // The short line continues the dash centred at 45, 5.5 px before its start: no dash of its
  // own (its part of that dash, then a gap).
  EXPECT_TRUE(pattern_centres(now[1], 16.0).empty());
  const double start = now[1].phase.front();
  EXPECT_NEAR(start - 16.0 * std::round(start / 16.0), 5.5, 1e-9);
}

TEST(centre_phase, other_meshes_and_periods_are_not_held) {
  const std::vector<Path> before = {straight(0, 100, 0, 3)};
  std::vector<Path> other_mesh = {straight(0, 100, 0.5, 0)};
  other_mesh[0].mesh = 1;
  EXPECT_EQ(centre_phase(other_mesh, before, kPeriod16, kHalf4, {}).paths, 0u);
  const PeriodOf by_mesh = [](uint32_t mesh, EdgeKind) { return mesh == 0 ? 16.0 : 20.0; };
  EXPECT_EQ(centre_phase(other_mesh, before, by_mesh, kHalf4, {}).paths, 0u);
  std::vector<Path> no_pattern = {straight(0, 100, 0.5, 0)};
  no_pattern[0].phase.clear();
  const PeriodOf none = [](uint32_t, EdgeKind) { return 0.0; };
  EXPECT_EQ(centre_phase(no_pattern, before, none, kHalf4, {}).paths, 0u);
  EXPECT_TRUE(no_pattern[0].phase.empty());
  // A periodic path without a phase yet (the pipeline's order: centres first) gets one.
  EXPECT_EQ(centre_phase(no_pattern, before, kPeriod16, kHalf4, {}).paths, 1u);
  expect_same(centre_xs(no_pattern[0]), centre_xs(before[0]));
}

TEST(centre_phase, a_ring_holds_its_centres_and_returns_a_whole_number_of_periods_on) {
  Path ring;
  ring.points = {{0, 0}, {40, 0}, {40, 40}, {0, 40}};
  ring.depth = {0, 0, 0, 0};
  ring.closed = true;
  ring.kind = EdgeKind::Silhouette;
  ring.phase = {5, 45, 85, 125, 165};  // centres 11 px and every 16 px on
  Path moved = ring;
  for (glm::dvec2& p : moved.points) p += glm::dvec2(0.5, 0.5);
  moved.phase = {0, 40, 80, 120, 160};
  std::vector<Path> now = {moved};
  const CentrePhaseStats st = centre_phase(now, {ring}, kPeriod16, kHalf4, {});
  EXPECT_EQ(st.carried, 10u);
  const double turn = now[0].phase.back() - now[0].phase.front();
  EXPECT_NEAR(turn, 160.0, 1e-9);
  EXPECT_EQ(now[0].phase.size(), now[0].points.size() + 1);
  const std::vector<PatternCentre> a = pattern_centres(ring, 16.0), b = pattern_centres(now[0], 16.0);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_LE(glm::length(a[i].p - b[i].p), 0.5 * std::sqrt(2.0) + 1e-9);
}
