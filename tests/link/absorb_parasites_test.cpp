#include "link/absorb_parasites.h"

#include <gtest/gtest.h>

#include <random>

#include "link/link_checks.h"

using namespace inkline;
using namespace inkline::test;

namespace {

Segment seg(glm::dvec2 a, glm::dvec2 b, uint32_t edge) { return segment(a, b, edge); }

Path path(std::vector<glm::dvec2> pts, uint32_t mesh = 0, bool closed = false) {
  Path p;
  p.points = std::move(pts);
  p.depth.assign(p.points.size(), 0.0);
  p.mesh = mesh;
  p.closed = closed;
  return p;
}

}  // namespace

// A short segment beside a longer one, at any angle, within reach: absorbed; a little
// beyond reach, or sticking out past the longer one's end: kept.
TEST(absorb_parasites, segments_beside_a_longer_one) {
  const std::vector<uint32_t> mesh = {0, 0};
  const Segment L = seg({0, 0}, {20, 0}, 0);
  struct Case {
    glm::dvec2 a, b;
    bool absorbed;
  };
  for (const Case& c : {Case{{5, 0.9}, {6, -0.9}, true},     // crossing at 60°, within 0.9 px
                        Case{{5, 1.0}, {8, 1.0}, true},      // exactly at the reach
                        Case{{5, 1.01}, {8, 1.01}, false},   // just beyond it
                        Case{{19, 0.5}, {21, 0.5}, false},   // past the end: not beside L
                        Case{{-0.5, 0.0}, {0.5, 0.0}, false}}) {  // half of it continues L's line
    SCOPED_TRACE(c.a.x);
    const AbsorbedSegments out = absorb_parasites({L, seg(c.a, c.b, 1)}, mesh, 1.0);
    EXPECT_EQ(out.absorbed, c.absorbed ? 1u : 0u);
    EXPECT_EQ(out.segments.size(), c.absorbed ? 1u : 2u);
    EXPECT_EQ(out.segments[0].a, L.a);  // the longer one always stays
  }
}

// A piece on a line between two others is not absorbed (linking needs it), nor one of
// another scene mesh; reach 0 keeps everything; a piece covered only by two kept ones
// together is absorbed.
TEST(absorb_parasites, continuations_meshes_and_unions) {
  const Segment A = seg({0, 0}, {10, 0}, 0), B = seg({11, 0}, {21, 0}, 1);
  EXPECT_EQ(absorb_parasites({A, B, seg({10, 0}, {11, 0}, 2)}, {0, 0, 0}, 1.0).absorbed, 0u);
  const Segment across = seg({8, 0.5}, {13, -0.5}, 2);  // beside A, then beside B
  EXPECT_EQ(absorb_parasites({A, B, across}, {0, 0, 0}, 1.0).absorbed, 0u);  // 10..11 beside neither
  const Segment C = seg({0, 0}, {10, 0}, 0), D = seg({9, 0.3}, {21, 0.3}, 1);
  EXPECT_EQ(absorb_parasites({C, D, across}, {0, 0, 0}, 1.0).absorbed, 1u);
  EXPECT_EQ(absorb_parasites({C, D, across}, {0, 0, 1}, 1.0).absorbed, 0u);  // other mesh
  EXPECT_EQ(absorb_parasites({C, D, across}, {0, 0, 0}, 0.0).absorbed, 0u);
}

// Paths: round ends; longest kept first; order of the survivors kept; a closed path too.
TEST(absorb_parasites, paths_within_reach_of_longer_ones) {
  std::vector<Path> paths = {path({{0, 0.5}, {1, 0.5}}),                    // beside the long one
                             path({{0, 0}, {10, 0}, {10, 10}}),             // the long one
                             path({{10.6, 10.6}, {10.5, 10.8}}),            // past its end, within 1 px of it
                             path({{5, 5}, {6, 5}}),                        // far from everything
                             path({{2, 0}, {4, 0.5}}, /*mesh=*/1),          // another mesh
                             path({{9.5, 4}, {10.5, 4}, {10.5, 5}}, 0, true)};  // a small loop on it
  EXPECT_EQ(absorb_parasite_paths(paths, 1.0), 3u);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0].points.size(), 3u);
  EXPECT_EQ(paths[1].points[0], glm::dvec2(5, 5));
  EXPECT_EQ(paths[2].mesh, 1u);
}

// Seeded: every point of what is absorbed stays within the reach of what is kept (checked by
// sampling, independently of the exact intervals), and what is kept is not all of it.
TEST(absorb_parasites, absorbed_points_stay_within_reach) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0, 30), step(-3, 3);
  size_t absorbed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Segment> segs;
    for (uint32_t i = 0; i < 40; ++i) {
      const glm::dvec2 a(pos(rng), pos(rng));
      segs.push_back(seg(a, a + glm::dvec2(step(rng), step(rng)), i));
    }
    const std::vector<uint32_t> mesh(40, 0);
    const AbsorbedSegments out = absorb_parasites(segs, mesh, 1.0);
    absorbed += out.absorbed;
    std::vector<Path> kept;
    for (const Segment& s : out.segments) kept.push_back(path({s.a, s.b}));
    std::vector<Segment> gone;
    for (const Segment& s : segs) {
      bool stays = false;
      for (const Segment& k : out.segments) stays = stays || (k.a == s.a && k.b == s.b);
      if (!stays) gone.push_back(s);
    }
    if (!gone.empty()) {
      EXPECT_LE(max_distance(gone, kept), 1.0 + 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(absorbed, 200u);
}
