#pragma once
// Connecting neighbouring particles into strokes (Bourdev §6.4).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh_geometry.h"
#include "core/path.h"
#include "options/particle_options.h"
#include "particles/particles.h"

namespace inkline {

/// A doubly linked list (or ring) of neighbouring particles: one stroke.
struct ParticleStroke {
  std::vector<uint32_t> particles;  // in stroke order, from the first (a ring: from its particle of least edge index)
  bool ring = false;
};

struct LinkedParticles {
  std::vector<ParticleStroke> strokes;
  size_t fast_links = 0, weighted_links = 0;  // neighbours chosen by the first and second pass
};

/// Chooses each particle's previous and next neighbour among its adjacent particles
/// (conditions 1-3 required: p2 has no next yet, p1 no previous, they touch; and both of the
/// same mesh), in two passes: the first links p1 after p2 when p1's edge followed p2's edge
/// last frame (4) and the edges share a vertex (5); the second, over the pairs left, weighs
/// 4-7 (7: p1's beginning pixel next to p2's end pixel) and links the pairs reaching
/// opt.link_threshold, best first. Sets prev/next in particles; every particle ends in
/// exactly one stroke. previous: last frame's particles (for condition 4).
LinkedParticles link_particles(std::vector<Particle>& particles, const MeshGeometry& g,
                               const ParticleState& previous, const ParticleOptions& opt = {});

/// A stroke's polyline: the beginning of each particle, averaged with the end of the one
/// before (§6.4, Fig. 6), and the last one's end (a ring closes instead). Depth likewise;
/// kind the union of its particles', mesh the first's.
Path stroke_path(const ParticleStroke& s, const std::vector<Particle>& particles);

}  // namespace inkline
