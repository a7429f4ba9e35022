#pragma once
// Covering the silhouette pixels with particles (Bourdev §6.3).
#include <functional>
#include <vector>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "core/segment.h"
#include "options/particle_options.h"
#include "particles/particles.h"
#include "raster/id_image.h"

namespace inkline {

struct ParticleCover {
  std::vector<Particle> particles;  // in the order their first pixel is met, row by row
  /// Per ID pixel (row-major), the particle covering it, or -1.
  std::vector<int32_t> label;
  size_t short_dropped = 0;     // particles under opt.min_particle_px (§7.2), not kept
  double short_length_px = 0.0; // their total length [output px]
};

/// The period of the pattern drawn over an edge of a mesh and kind [output px]; 0 when it is
/// not periodic.
using PeriodOf = std::function<double(uint32_t mesh, EdgeKind kind)>;

/// Every 8-connected set of pixels of one feature edge in img becomes a particle (an
/// iterative depth-first traversal): its span t0, t1 from the pixel centres projected onto
/// the edge's image-space line, its beginning and end pixels. for_strokes (particles to be
/// linked into strokes, §6.4): the span reaches half a pixel beyond the outermost centres,
/// and the particles whose pixels touch each are found (adjacent, sorted).
/// Particles shorter than opt.min_particle_px are dropped (their pixels labelled -1). No
/// phase is set. windows (ID px, each x0, y0, x1, y1 inclusive): when given, only the
/// particles with a pixel inside one of them are covered (each whole).
ParticleCover cover_particles(const IdImage& img, const MeshGeometry& g, const Camera& cam,
                              const std::vector<FeatureEdge>& features, const PeriodOf& period_of,
                              const ParticleOptions& opt = {}, bool for_strokes = true,
                              const std::vector<glm::ivec4>* windows = nullptr);

/// Particles of exact visibility (no ID image): each visible segment is one, its span the
/// segment's (the paper's particle is "a segment on the screen projection of a silhouette
/// edge"), its direction the edge's as cover_particles gives it; no pixels, no adjacency.
std::vector<Particle> segment_particles(const std::vector<Segment>& segments, const MeshGeometry& g,
                                        const Camera& cam, const PeriodOf& period_of,
                                        const ParticleOptions& opt = {});

}  // namespace inkline
