// The linked paths' phases from the particles they pass over (particles/path_phase.h).
#include "particles/path_phase.h"

#include <gtest/gtest.h>

#include <cmath>

#include "particles/phase.h"

using namespace inkline;

namespace {

const PeriodOf kPeriod16 = [](uint32_t, EdgeKind) { return 16.0; };

Path straight_path(double length) {
  Path p;
  p.points = {{0.0, 0.0}, {length * 0.5, 0.0}, {length, 0.0}};
  p.depth = {0.0, 0.0, 0.0};
  p.kind = EdgeKind::Silhouette;
  return p;
}

// Particles of 10 px along y = 0.3, every one with the phase 7 + x at its beginning, read in
// its own direction (reversed ones run −x and read the phase negated).
std::vector<Particle> particles_along(double length, bool reversed_every_other) {
  std::vector<Particle> ps;
  for (int i = 0; i * 10.0 < length; ++i) {
    Particle p;
    p.kind = EdgeKind::Silhouette;
    p.period = 16.0;
    const bool rev = reversed_every_other && i % 2 == 1;
    const glm::dvec2 lo(10.0 * i, 0.3), hi(10.0 * i + 10.0, 0.3);
    p.a = rev ? hi : lo;
    p.b = rev ? lo : hi;
    p.dir = rev ? glm::dvec2(-1.0, 0.0) : glm::dvec2(1.0, 0.0);
    p.has_phase = true;
    p.phase = phase::norm(rev ? -(7.0 + p.a.x) : 7.0 + p.a.x, 16.0);
    ps.push_back(p);
  }
  return ps;
}

}  // namespace

TEST(path_phase, a_path_takes_the_phase_its_particles_agree_on) {
  for (bool reversed : {false, true}) {
    for (bool stretching : {false, true}) {
      SCOPED_TRACE(std::string(reversed ? "some reversed" : "all along") + (stretching ? ", stretching" : ""));
      std::vector<Path> paths = {straight_path(100.0)};
      std::vector<Particle> ps = particles_along(100.0, reversed);
      StrokePhaseOptions sp;
      sp.stretching = stretching;
      sp.elasticity = 0.2;
      const PathPhaseStats st = path_phase(paths, ps, kPeriod16, sp);
      EXPECT_EQ(st.claimed, ps.size());
      ASSERT_EQ(paths[0].phase.size(), 3u);
      for (size_t v = 0; v < 3; ++v)
        EXPECT_NEAR(std::abs(phase::diff(phase::norm(paths[0].phase[v], 16.0),
                                         phase::norm(7.0 + paths[0].points[v].x, 16.0), 16.0)),
                    0.0, 1e-9);
      // The particles take back the phase drawn at their beginnings (unchanged here).
      std::vector<Particle> again = particles_along(100.0, reversed);
      for (size_t i = 0; i < ps.size(); ++i)
        EXPECT_NEAR(std::abs(phase::diff(ps[i].phase, again[i].phase, 16.0)), 0.0, 1e-9);
    }
  }
}

TEST(path_phase, particles_off_the_path_or_across_it_are_not_its_own) {
  std::vector<Path> paths = {straight_path(100.0)};
  std::vector<Particle> ps = particles_along(100.0, false);
  for (Particle& p : ps) p.a.y = p.b.y = 3.0;  // 3 px away: another line
  Particle across;  // crossing the path at right angles
  across.kind = EdgeKind::Silhouette;
  across.period = 16.0;
  across.a = {50.0, -5.0};
  across.b = {50.0, 5.0};
  across.dir = {0.0, 1.0};
  across.has_phase = true;
  ps.push_back(across);
  EXPECT_EQ(path_phase(paths, ps, kPeriod16, {}).claimed, 0u);
  // No particle: the path starts its pattern at 0.
  EXPECT_DOUBLE_EQ(paths[0].phase[0], 0.0);
  EXPECT_DOUBLE_EQ(paths[0].phase[2], 100.0);
}

TEST(path_phase, non_periodic_paths_get_no_phase) {
  std::vector<Path> paths = {straight_path(100.0)};
  std::vector<Particle> ps = particles_along(100.0, false);
  path_phase(paths, ps, [](uint32_t, EdgeKind) { return 0.0; }, {});
  EXPECT_TRUE(paths[0].phase.empty());
}

TEST(path_phase, a_closed_path_has_a_phase_at_its_return) {
  Path ring;
  ring.points = {{0, 0}, {40, 0}, {40, 40}, {0, 40}};
  ring.depth = {0, 0, 0, 0};
  ring.closed = true;
  std::vector<Path> paths = {ring};
  std::vector<Particle> none;
  path_phase(paths, none, kPeriod16, {});
  ASSERT_EQ(paths[0].phase.size(), 5u);
  EXPECT_DOUBLE_EQ(paths[0].phase[4] - paths[0].phase[0], 160.0);
}

TEST(path_phase, a_path_over_two_patterns_is_cut_between_them) {
  // The first 60 px were drawn the frame before with phase 7 + x, the rest with 7 + x + 6
  // (6 px apart: more than P/8): the path is drawn in two pieces, each keeping its pattern.
  std::vector<Path> paths = {straight_path(100.0)};
  std::vector<Particle> ps = particles_along(100.0, false);
  for (Particle& p : ps)
    if (p.a.x >= 60.0) p.phase = phase::norm(p.phase + 6.0, 16.0);
  const PathPhaseStats st = path_phase(paths, ps, kPeriod16, {});
  EXPECT_EQ(st.cut_paths, 1u);
  EXPECT_EQ(st.pieces, 2u);
  ASSERT_EQ(paths.size(), 2u);
  // The cut lies between the runs' last and first particles (beginnings at 50 and 60).
  EXPECT_NEAR(paths[0].points.front().x, 0.0, 1e-9);
  EXPECT_NEAR(paths[0].points.back().x, 55.0, 1e-9);
  EXPECT_NEAR(paths[1].points.front().x, 55.0, 1e-9);
  EXPECT_NEAR(paths[1].points.back().x, 100.0, 1e-9);
  for (const Path& piece : paths) {
    ASSERT_EQ(piece.phase.size(), piece.points.size());
    ASSERT_EQ(piece.depth.size(), piece.points.size());
    EXPECT_EQ(piece.kind, EdgeKind::Silhouette);
    const double shift = &piece == &paths[0] ? 0.0 : 6.0;
    for (size_t v = 0; v < piece.points.size(); ++v)
      EXPECT_NEAR(std::abs(phase::diff(phase::norm(piece.phase[v], 16.0),
                                       phase::norm(7.0 + piece.points[v].x + shift, 16.0), 16.0)),
                  0.0, 1e-9);
  }
}

TEST(path_phase, a_lone_disagreeing_particle_or_a_near_one_does_not_cut) {
  for (double shift : {1.5, 6.0}) {  // 1.5 px: within P/8, the same pattern
    SCOPED_TRACE(shift);
    std::vector<Path> paths = {straight_path(100.0)};
    std::vector<Particle> ps = particles_along(100.0, false);
    if (shift > 2.0) {
      ps[5].phase = phase::norm(ps[5].phase + shift, 16.0);  // one particle alone
    } else {
      for (Particle& p : ps)
        if (p.a.x >= 60.0) p.phase = phase::norm(p.phase + shift, 16.0);
    }
    const PathPhaseStats st = path_phase(paths, ps, kPeriod16, {});
    EXPECT_EQ(st.cut_paths, 0u);
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_EQ(paths[0].phase.size(), paths[0].points.size());
  }
}
