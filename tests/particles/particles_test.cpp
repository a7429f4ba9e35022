// Silhouette particles on real ID images (Bourdev §6.3, §6.2, §6.4): what covering, phase
// propagation and linking give on a sphere, whose outline is one convex loop, and on the
// triceratops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "particles/cover_particles.h"
#include "particles/link_particles.h"
#include "particles/phase.h"
#include "particles/propagate_phase.h"
#include "raster/scene_renderers.h"
#include "scene/build_geometry.h"
#include "scene/procedural_mesh.h"
#include "silhouette/detect_edges.h"
#include "support/scenes.h"

using namespace inkline;

namespace {

struct Covered {
  MeshGeometry g;
  Camera cam;
  DetectedEdges detected;
  IdImage img;
  ParticleCover cover;
};

// The sphere seen from the foundation eye, its ID image covered with particles of period P.
std::unique_ptr<Covered> sphere_cover(double P = 16.0, const ParticleOptions& opt = {}) {
  auto c = std::make_unique<Covered>();
  append_geometry(c->g, make_uv_sphere(0.5, 96, 48), glm::dmat4(1.0), 0);
  c->cam = test::foundation_camera(c->g);
  c->detected = detect_edges(c->g, c->cam);
  SceneRenderers renderers(c->g, FrameOptions{});
  c->img = renderers.ids().render(c->cam, c->detected.features, 1.0);
  c->cover = cover_particles(c->img, c->g, c->cam, c->detected.features,
                             [P](uint32_t, EdgeKind) { return P; }, opt);
  return c;
}

}  // namespace

TEST(cover_particles, every_feature_pixel_belongs_to_one_particle_of_its_edge) {
  auto c = sphere_cover();
  ASSERT_GT(c->cover.particles.size(), 50u);
  size_t feature_pixels = 0;
  for (size_t i = 0; i < c->img.ids.size(); ++i) {
    const uint32_t id = c->img.ids[i];
    const int32_t l = c->cover.label[i];
    if (!c->img.is_feature(id)) {
      EXPECT_EQ(l, -1);
      continue;
    }
    ++feature_pixels;
    ASSERT_GE(l, 0);
    EXPECT_EQ(c->cover.particles[size_t(l)].edge, c->detected.features[c->img.feature_index(id)].edge);
  }
  size_t counted = 0;
  for (const Particle& p : c->cover.particles) {
    counted += p.pixels;
    EXPECT_LE(p.t0, p.t1);
    EXPECT_GE(p.t0, 0.0);
    EXPECT_LE(p.t1, 1.0);
    EXPECT_NEAR(glm::length(p.dir), 1.0, 1e-12);
    EXPECT_EQ(p.period, 16.0);
    EXPECT_FALSE(p.has_phase);
    // Its span lies along its direction.
    if (p.length() > 1e-9) {
      EXPECT_GT(glm::dot(p.b - p.a, p.dir), 0.0);
    }
  }
  EXPECT_EQ(counted, feature_pixels);
}

TEST(cover_particles, adjacency_is_symmetric_and_the_outline_runs_one_way) {
  auto c = sphere_cover();
  const auto& ps = c->cover.particles;
  size_t similar = 0, pairs = 0;
  for (uint32_t i = 0; i < ps.size(); ++i)
    for (uint32_t j : ps[i].adjacent) {
      ASSERT_LT(j, ps.size());
      EXPECT_NE(i, j);
      EXPECT_TRUE(std::binary_search(ps[j].adjacent.begin(), ps[j].adjacent.end(), i));
      ++pairs;
      similar += glm::dot(ps[i].dir, ps[j].dir) > 0.0;
    }
  // The sphere's outline, oriented counter-clockwise round the visible surface: touching
  // particles run the same way (a reversed orientation would halve this).
  ASSERT_GT(pairs, 100u);
  EXPECT_GT(double(similar) / double(pairs), 0.95);
}

TEST(cover_particles, short_particles_are_dropped_and_counted) {
  auto all = sphere_cover();
  ParticleOptions opt;
  opt.min_particle_px = 2.0;
  auto some = sphere_cover(16.0, opt);
  size_t short_ones = 0;
  for (const Particle& p : all->cover.particles) short_ones += p.length() < 2.0;
  ASSERT_GT(short_ones, 0u);
  EXPECT_EQ(some->cover.short_dropped, short_ones);
  EXPECT_EQ(some->cover.particles.size() + short_ones, all->cover.particles.size());
  for (const Particle& p : some->cover.particles) EXPECT_GE(p.length(), 2.0);
}

TEST(link_particles, the_sphere_outline_becomes_few_long_strokes) {
  auto c = sphere_cover();
  std::vector<Particle>& ps = c->cover.particles;
  const LinkedParticles linked = link_particles(ps, c->g, ParticleState{});
  std::vector<int> in_stroke(ps.size(), 0);
  size_t longest = 0;
  for (const ParticleStroke& s : linked.strokes) {
    longest = std::max(longest, s.particles.size());
    for (size_t k = 0; k < s.particles.size(); ++k) {
      ++in_stroke[s.particles[k]];
      const Particle& p = ps[s.particles[k]];
      if (k + 1 < s.particles.size()) {
        EXPECT_EQ(p.next, int32_t(s.particles[k + 1]));
      }
      if (k > 0) {
        EXPECT_EQ(p.prev, int32_t(s.particles[k - 1]));
      }
    }
    const Path path = stroke_path(s, ps);
    EXPECT_EQ(path.points.size(), s.particles.size() + (path.closed ? 0 : 1));
  }
  for (int n : in_stroke) EXPECT_EQ(n, 1);  // every particle in exactly one stroke
  EXPECT_EQ(linked.fast_links, 0u);         // no frame before: condition 4 never holds
  // Most particles are linked: the outline is a few long strokes, not a dust of particles.
  EXPECT_LT(linked.strokes.size(), ps.size() / 4);
  EXPECT_GT(longest, ps.size() / 4);
}

TEST(link_particles, the_frame_before_links_in_the_fast_pass) {
  auto c = sphere_cover();
  std::vector<Particle> first = c->cover.particles;
  link_particles(first, c->g, ParticleState{});
  ParticleState before;
  before.particles = first;
  std::vector<Particle> again = c->cover.particles;
  const LinkedParticles linked = link_particles(again, c->g, before);
  EXPECT_GT(linked.fast_links, 0u);
  size_t same = 0, linked_first = 0;
  for (size_t i = 0; i < first.size(); ++i) {
    linked_first += first[i].next >= 0;
    same += first[i].next >= 0 && again[i].next == first[i].next;
  }
  EXPECT_GT(double(same) / double(linked_first), 0.95);
}

TEST(propagate_phase, the_same_frame_again_carries_every_phase_unchanged) {
  for (PhaseCarry carry : {PhaseCarry::Image, PhaseCarry::Edge}) {
    SCOPED_TRACE(carry == PhaseCarry::Image ? "image" : "edge");
    ParticleOptions opt;
    opt.carry = carry;
    auto c = sphere_cover(16.0, opt);
    // The frame before: every particle with a phase, as a path would give it, and its edge's.
    ParticleState before;
    before.particles = c->cover.particles;
    for (size_t i = 0; i < before.particles.size(); ++i) {
      Particle& p = before.particles[i];
      p.has_phase = true;
      p.phase = phase::norm(3.7 * double(i), p.period);
      before.edge_phases.push_back({p.edge, p.forward, p.period, phase::norm(p.phase - p.origin_offset_px, p.period)});
      Path path;  // one path per particle, along it
      path.points = {p.a, p.b};
      path.mesh = p.mesh;
      path.phase = {p.phase, p.phase + p.length()};
      before.paths.push_back(path);
    }
    std::sort(before.edge_phases.begin(), before.edge_phases.end(),
              [](const EdgePhase& x, const EdgePhase& y) { return x.edge < y.edge; });
    before.edge_phases.erase(std::unique(before.edge_phases.begin(), before.edge_phases.end(),
                                         [](const EdgePhase& x, const EdgePhase& y) { return x.edge == y.edge; }),
                             before.edge_phases.end());
    ParticleCover now = c->cover;
    const PropagatedPhases got = propagate_phase(now, &c->img, before, opt);
    EXPECT_EQ(got.carried, now.particles.size());
    size_t exact = 0;
    for (size_t i = 0; i < now.particles.size(); ++i) {
      const Particle& p = now.particles[i];
      ASSERT_TRUE(p.has_phase);
      EXPECT_EQ(p.source, Particle::Source::Carried);
      exact += std::abs(phase::diff(p.phase, before.particles[i].phase, p.period)) < 1e-6;
    }
    // Image: a particle's own path is at distance 0, but a touching one may be as near.
    EXPECT_GT(double(exact) / double(now.particles.size()), carry == PhaseCarry::Edge ? 0.9 : 0.8);
  }
}

TEST(propagate_phase, a_turned_sphere_passes_phases_to_the_new_silhouette_edges) {
  // The sphere turned by half a facet: most silhouette edges change, the outline does not.
  ParticleOptions opt;
  opt.carry = PhaseCarry::Edge;
  auto c = sphere_cover(16.0, opt);
  ParticleState before;
  before.particles = c->cover.particles;
  for (Particle& p : before.particles) p.has_phase = true, p.phase = 5.0;
  MeshGeometry turned;
  append_geometry(turned, make_uv_sphere(0.5, 96, 48),
                  glm::rotate(glm::dmat4(1.0), glm::radians(360.0 / 96 / 2), glm::dvec3(0, 0, 1)), 0);
  const DetectedEdges detected = detect_edges(turned, c->cam);
  SceneRenderers renderers(turned, FrameOptions{});
  const IdImage img = renderers.ids().render(c->cam, detected.features, 1.0);
  ParticleCover now = cover_particles(img, turned, c->cam, detected.features,
                                      [](uint32_t, EdgeKind) { return 16.0; }, opt);
  const PropagatedPhases got = propagate_phase(now, &img, before, opt);
  EXPECT_GT(got.searches, 0u);
  EXPECT_GT(got.found, got.searches / 2);
  EXPECT_GT(got.propagated, 0u);
  for (const Particle& p : now.particles)
    if (p.source == Particle::Source::Propagated) {
      EXPECT_TRUE(p.has_phase);
    }
}
