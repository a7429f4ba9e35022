#pragma once
// The particles stage as render_frame runs it in a coherent sequence (Bourdev §6): cover
// the ID image's feature pixels with particles (§6.3), give them the phases of the frame
// before (§6.2), link them into strokes (§6.4) and compute the phase along each (§6.5).
#include <vector>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"
#include "core/stage_times.h"
#include "options/particle_options.h"
#include "particles/cover_particles.h"
#include "particles/particles.h"
#include "particles/path_phase.h"
#include "raster/id_image.h"

namespace inkline {

struct ParticlePaths {
  std::vector<Path> paths;  // §6.4 strokes (when not given paths), with Path::phase when periodic
  ParticleState state;      // this frame's particles and edge phases, for the next
  size_t particles = 0, carried = 0, propagated = 0;
  size_t short_dropped = 0;        // §7.2
  double short_length_px = 0.0;    // [output px]
  size_t fast_links = 0, weighted_links = 0;  // §6.4 (particle strokes)
  size_t claimed = 0;  // particles that gave their phase to a given path (path_phase)
  size_t cut_paths = 0;  // given paths cut between runs of particles that disagree (path_phase)
  // PhaseCarry::Centres (centre_phase): the centres on the paths the centres phased, those
  // held from the frame before, those put in wide gaps; the paths that took on a pattern met
  // beyond their end; the paths cut where two patterns of the frame before meet.
  size_t centres = 0, centres_carried = 0, centres_inserted = 0, centres_joined = 0, centres_cut_paths = 0;
  double phase_change_px = 0.0;    // mean |diff| between carried and final phases [output px]
  double period_mean_px = 0.0;     // length-weighted mean of the pattern's period on screen
  double period_spread_px = 0.0;   // its length-weighted standard deviation [output px]
  StageTimes ms;                   // particles.cover, .phase, .path_phase, .centre_phase, .link, .stroke_phase
};

/// PhaseCarry::Centres (non-stretching, settle 0, given paths): the centres the frame before
/// drew are held first (centre_phase), and the particles are covered, carried and give their
/// phases (path_phase) only around and to the paths no centre reached. half_of: half the part
/// of the pattern drawn at its own pace around each centre. previous: what the frame before handed on (empty: a first frame, every phase new).
/// linked: the frame's paths from overlap correction and linking (hybrid §5), which then take
/// their phases from the particles they pass over (path_phase) and out.paths stays empty;
/// null: the particles are linked into strokes (§6.4), which become out.paths, each with its
/// phase (§6.5).
/// img: the ID image, whose pixels the particles cover (§6.3); null (exact visibility): the
/// visible segments are the particles (segment_particles).
ParticlePaths particle_paths(const IdImage* img, const std::vector<Segment>& segments,
                             const MeshGeometry& g, const Camera& cam,
                             const std::vector<FeatureEdge>& features, const PeriodOf& period_of,
                             const PeriodOf& half_of, const ParticleState& previous, const ParticleOptions& opt,
                             std::vector<Path>* linked);

}  // namespace inkline
