#include "link/correct_overlaps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/math.h"
#include "geom/predicates.h"

using namespace inkline;

namespace {

Segment seg(glm::dvec2 a, glm::dvec2 b, uint32_t edge, std::vector<uint32_t> nb = {}) {
  Segment s;
  s.a = a;
  s.b = b;
  s.edge = edge;
  s.neighbours = std::move(nb);
  return s;
}

double angle_deg(const Segment& s, const Segment& t) {
  const glm::dvec2 u = s.b - s.a, v = t.b - t.a;
  return std::atan2(std::fabs(u.x * v.y - u.y * v.x), std::fabs(glm::dot(u, v))) * 180.0 / kPi;
}

// Length of the union of the segments' projections onto the x axis.
double covered_x(std::vector<Segment> segs) {
  std::vector<std::pair<double, double>> iv;
  for (const auto& s : segs) iv.emplace_back(std::min(s.a.x, s.b.x), std::max(s.a.x, s.b.x));
  std::sort(iv.begin(), iv.end());
  if (iv.empty()) return 0.0;
  double total = 0, lo = iv[0].first, hi = iv[0].second;
  for (auto [a, b] : iv) {
    if (a > hi) total += hi - lo, lo = a, hi = b;
    else hi = std::max(hi, b);
  }
  return total + (hi - lo);
}

// Whether two segments overlap (one endpoint projects strictly inside the other) and are
// nearly parallel: what correction must leave none of.
// Distance from p to segment s.
double distance(glm::dvec2 p, const Segment& s) {
  const glm::dvec2 d = s.b - s.a;
  const double t = std::clamp(glm::dot(p - s.a, d) / glm::dot(d, d), 0.0, 1.0);
  return glm::length(s.a + d * t - p);
}

bool overlap_nearly_parallel(const Segment& s, const Segment& t, double max_deg) {
  if (angle_deg(s, t) >= max_deg) return false;
  return geom::projects_strictly_inside(t.a, s.a, s.b) || geom::projects_strictly_inside(t.b, s.a, s.b) ||
         geom::projects_strictly_inside(s.a, t.a, t.b) || geom::projects_strictly_inside(s.b, t.a, t.b);
}

}  // namespace

// Figure 4a: overlapping ends meet at the midpoint between them.
TEST(correct_overlaps, overlapping_ends_meet_at_their_midpoint) {
  const auto out = correct_overlaps({seg({0, 0}, {10, 0}, 0, {1}), seg({8, 0.1}, {20, 0.2}, 1)});
  ASSERT_EQ(out.segments.size(), 2u);
  EXPECT_EQ(out.merged, 1u);
  EXPECT_EQ(out.eliminated, 0u);
  EXPECT_EQ(out.segments[0].b, glm::dvec2(9, 0.05));
  EXPECT_EQ(out.segments[1].a, glm::dvec2(9, 0.05));
  EXPECT_EQ(out.segments[0].a, glm::dvec2(0, 0));
  EXPECT_EQ(out.segments[1].b, glm::dvec2(20, 0.2));
}

// Figure 4b: a shorter segment along a longer one is eliminated; depth and t follow.
TEST(correct_overlaps, shorter_segment_along_a_longer_one_is_eliminated) {
  const auto out = correct_overlaps({seg({0, 0}, {10, 0}, 0, {1}), seg({3, 0.5}, {6, 0.5}, 1)});
  ASSERT_EQ(out.segments.size(), 1u);
  EXPECT_EQ(out.segments[0].edge, 0u);
  EXPECT_EQ(out.eliminated, 1u);
}

// Not adjacent (no neighbour), not nearly parallel (2°), or not overlapping: untouched.
TEST(correct_overlaps, leaves_other_pairs_alone) {
  EXPECT_EQ(correct_overlaps({seg({0, 0}, {10, 0}, 0), seg({3, 0.5}, {6, 0.5}, 1)}).segments.size(), 2u);
  const double r = 2.0 * kPi / 180.0;
  const auto tilted = correct_overlaps({seg({0, 0}, {10, 0}, 0, {1}), seg({3, 0}, {3 + 5 * std::cos(r), 5 * std::sin(r)}, 1)});
  EXPECT_EQ(tilted.segments.size(), 2u);
  EXPECT_EQ(tilted.merged, 0u);
  const auto apart = correct_overlaps({seg({0, 0}, {10, 0}, 0, {1}), seg({10, 0}, {20, 0}, 1)});
  EXPECT_EQ(apart.merged + apart.eliminated, 0u);
  EXPECT_EQ(correct_overlaps({seg({1, 1}, {1, 1}, 0)}).eliminated, 1u);  // zero length
}

// Seeded random sets of nearly collinear, overlapping segments (lateral offsets up to 1.6 px):
// after the paper's correction (absorb_px 0) no two overlap and are nearly parallel, after
// the default one (within 1 px) only pairs more than 1 px apart do; either way the covered
// length is unchanged within 1 px.
TEST(correct_overlaps, random_nearly_collinear_sets) {
  std::mt19937 rng(20240607);
  std::uniform_real_distribution<double> x0(0, 200), len(0.5, 40), off(-0.8, 0.8), ang(-0.6, 0.6);
  std::uniform_int_distribution<int> count(2, 30);
  size_t merged = 0, eliminated = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Segment> segs;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      const double x = x0(rng), l = len(rng), y = off(rng), a = ang(rng) * kPi / 180.0;
      glm::dvec2 p(x, y), q(x + l * std::cos(a), y + l * std::sin(a));
      if (rng() % 2) std::swap(p, q);  // either direction
      segs.push_back(seg(p, q, uint32_t(i)));
    }
    // Adjacent (within the 2 px probes): all of them here, as one band.
    for (auto& s : segs)
      for (int j = 0; j < n; ++j)
        if (uint32_t(j) != s.edge) s.neighbours.push_back(uint32_t(j));
    const double before = covered_x(segs);
    LinkOptions paper;  // the paper's rule: no bound on how far apart the pair may lie
    paper.absorb_px = 0.0;
    const CorrectedSegments out = correct_overlaps(segs, paper);
    merged += out.merged;
    eliminated += out.eliminated;
    EXPECT_EQ(out.segments.size() + out.eliminated, segs.size());
    for (size_t i = 0; i < out.segments.size(); ++i)
      for (size_t j = i + 1; j < out.segments.size(); ++j)
        EXPECT_FALSE(overlap_nearly_parallel(out.segments[i], out.segments[j], 1.0))
            << "trial " << trial << " pair " << i << "," << j << ": (" << out.segments[i].a.x << "," << out.segments[i].a.y << ")-(" << out.segments[i].b.x << "," << out.segments[i].b.y << ") (" << out.segments[j].a.x << "," << out.segments[j].a.y << ")-(" << out.segments[j].b.x << "," << out.segments[j].b.y << ") angle " << angle_deg(out.segments[i], out.segments[j]);
    EXPECT_NEAR(covered_x(out.segments), before, 1.0) << "trial " << trial;
    // With the default reach (1 px) a pair may stay overlapping and nearly parallel only when
    // correcting it would move a point farther than the reach: an overlapping end lies more
    // than 1 px from the other segment.
    const CorrectedSegments near = correct_overlaps(segs);
    EXPECT_NEAR(covered_x(near.segments), before, 1.0) << "trial " << trial;
    for (size_t i = 0; i < near.segments.size(); ++i)
      for (size_t j = i + 1; j < near.segments.size(); ++j) {
        const Segment &s = near.segments[i], &t = near.segments[j];
        if (!overlap_nearly_parallel(s, t, 1.0)) continue;
        double farthest = 0.0;
        for (const auto& [p, other] : {std::pair{s.a, &t}, std::pair{s.b, &t}, std::pair{t.a, &s}, std::pair{t.b, &s}})
          if (geom::projects_strictly_inside(p, other->a, other->b)) farthest = std::max(farthest, distance(p, *other));
        EXPECT_GT(farthest, 1.0) << "trial " << trial << " pair " << i << "," << j;
      }
  }
  EXPECT_GT(merged, 100u);  // both rules were exercised
  EXPECT_GT(eliminated, 100u);
}

// Within reach (LinkOptions::absorb_px, default 1 px): a correction moves no drawn point
// farther than that, so a nearly parallel segment 1.5 px beside a longer one stays, 0.5 px
// beside it is eliminated; with absorb_px 0 (the paper as written) both go.
TEST(correct_overlaps, corrections_stay_within_reach) {
  for (double offset : {0.5, 1.5}) {
    SCOPED_TRACE(offset);
    Segment L = seg({0, 0}, {20, 0}, 0), s = seg({5, offset}, {12, offset}, 1);
    L.neighbours = {1};
    s.neighbours = {0};
    EXPECT_EQ(correct_overlaps({L, s}).segments.size(), offset < 1.0 ? 1u : 2u);
    LinkOptions paper;
    paper.absorb_px = 0.0;
    EXPECT_EQ(correct_overlaps({L, s}, paper).segments.size(), 1u);
    // Overlapping at their ends: merged only within reach.
    Segment t = seg({15, offset}, {30, offset}, 1);
    t.neighbours = {0};
    const CorrectedSegments m = correct_overlaps({L, t});
    EXPECT_EQ(m.merged, offset < 1.0 ? 1u : 0u);
  }
}
