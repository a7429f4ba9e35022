#include "particles/link_particles.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/math.h"

namespace inkline {
namespace {

bool edges_share_vertex(const MeshGeometry& g, uint32_t e1, uint32_t e2) {
  const MeshEdge &a = g.edges[e1], &b = g.edges[e2];
  return a.v0 == b.v0 || a.v0 == b.v1 || a.v1 == b.v0 || a.v1 == b.v1;
}

}  // namespace

LinkedParticles link_particles(std::vector<Particle>& particles, const MeshGeometry& g,
                               const ParticleState& previous, const ParticleOptions& opt) {
  LinkedParticles out;
  for (Particle& p : particles) p.prev = p.next = -1;

  // Condition 4's record: (edge, the edge of its next neighbour) last frame, sorted.
  std::vector<std::pair<uint32_t, uint32_t>> followed;
  for (const Particle& p : previous.particles)
    if (p.next >= 0 && size_t(p.next) < previous.particles.size())
      followed.emplace_back(p.edge, previous.particles[size_t(p.next)].edge);
  std::sort(followed.begin(), followed.end());
  auto was_next = [&](uint32_t e2, uint32_t e1) {
    return std::binary_search(followed.begin(), followed.end(), std::make_pair(e2, e1));
  };

  const double cos_similar = std::cos(radians(opt.similar_direction_deg));
  auto link = [&](uint32_t p2, uint32_t p1) {
    particles[p2].next = int32_t(p1);
    particles[p1].prev = int32_t(p2);
  };
  auto allowed = [&](uint32_t p2, uint32_t p1) {  // conditions 1-3 (3: p1 is in p2's list)
    return p1 != p2 && particles[p2].next < 0 && particles[p1].prev < 0 &&
           particles[p1].mesh == particles[p2].mesh;
  };

  // First pass: 4 and 5.
  for (uint32_t p2 = 0; p2 < particles.size(); ++p2)
    for (uint32_t p1 : particles[p2].adjacent)
      if (allowed(p2, p1) && particles[p1].edge != particles[p2].edge &&
          was_next(particles[p2].edge, particles[p1].edge) &&
          edges_share_vertex(g, particles[p1].edge, particles[p2].edge)) {
        link(p2, p1);
        ++out.fast_links;
        break;
      }

  // Second pass: the weighted sum of 4-7, best pairs first.
  struct Candidate {
    double score;
    uint32_t p2, p1;
  };
  std::vector<Candidate> candidates;
  for (uint32_t p2 = 0; p2 < particles.size(); ++p2) {
    if (particles[p2].next >= 0) continue;
    for (uint32_t p1 : particles[p2].adjacent) {
      if (!allowed(p2, p1)) continue;
      const Particle &a = particles[p2], &b = particles[p1];
      const bool c4 = a.edge != b.edge && was_next(a.edge, b.edge);
      const bool c5 = a.edge != b.edge && edges_share_vertex(g, a.edge, b.edge);
      const bool c6 = glm::dot(a.direction(), b.direction()) >= cos_similar;
      const glm::ivec2 gap = b.begin_pixel - a.end_pixel;
      const bool c7 = std::abs(gap.x) <= 1 && std::abs(gap.y) <= 1;
      const double score = opt.weight_previous * c4 + opt.weight_adjacent_edges * c5 +
                           opt.weight_direction * c6 + opt.weight_pixels * c7;
      if (score >= opt.link_threshold) candidates.push_back({score, p2, p1});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  for (const Candidate& c : candidates)
    if (allowed(c.p2, c.p1)) {
      link(c.p2, c.p1);
      ++out.weighted_links;
    }

  // Lists from their first particle, then the rings left, each from its least edge.
  std::vector<uint8_t> taken(particles.size(), 0);
  for (uint32_t i = 0; i < particles.size(); ++i) {
    if (particles[i].prev >= 0) continue;
    ParticleStroke s;
    for (int32_t k = int32_t(i); k >= 0 && !taken[size_t(k)]; k = particles[size_t(k)].next) {
      taken[size_t(k)] = 1;
      s.particles.push_back(uint32_t(k));
    }
    out.strokes.push_back(std::move(s));
  }
  for (uint32_t i = 0; i < particles.size(); ++i) {
    if (taken[i]) continue;
    uint32_t start = i;  // the ring's particle of least edge (then index): stable across frames
    for (int32_t k = particles[i].next; k >= 0 && uint32_t(k) != i; k = particles[size_t(k)].next)
      if (particles[size_t(k)].edge < particles[start].edge) start = uint32_t(k);
    ParticleStroke s;
    s.ring = true;
    for (int32_t k = int32_t(start); !taken[size_t(k)]; k = particles[size_t(k)].next) {
      taken[size_t(k)] = 1;
      s.particles.push_back(uint32_t(k));
    }
    out.strokes.push_back(std::move(s));
  }
  return out;
}

Path stroke_path(const ParticleStroke& s, const std::vector<Particle>& particles) {
  Path path;
  const size_t n = s.particles.size();
  path.closed = s.ring && n >= 2;
  path.mesh = particles[s.particles[0]].mesh;
  for (size_t i = 0; i < n; ++i) {
    const Particle& p = particles[s.particles[i]];
    path.kind = path.kind | p.kind;
    if (i == 0 && !path.closed) {
      path.points.push_back(p.a);
      path.depth.push_back(p.za);
      continue;
    }
    const Particle& before = particles[s.particles[(i + n - 1) % n]];
    path.points.push_back((before.b + p.a) * 0.5);
    path.depth.push_back((before.zb + p.za) * 0.5);
  }
  if (!path.closed) {
    const Particle& last = particles[s.particles[n - 1]];
    path.points.push_back(last.b);
    path.depth.push_back(last.zb);
  }
  return path;
}

}  // namespace inkline
