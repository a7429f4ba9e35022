#pragma once
// The phase of the frame's linked paths from the particles they pass over: how the particles
// (Bourdev §6) give their phase to the paths overlap correction and linking made (hybrid §5),
// so that one pipeline makes the geometry and the particles carry its pattern in time.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/path.h"
#include "options/particle_options.h"
#include "particles/cover_particles.h"
#include "particles/stroke_phase.h"

namespace inkline {

struct PathPhaseStats {
  size_t claimed = 0;    // particles that gave their phase to a path and took its phase back
  size_t cut_paths = 0;  // paths cut between runs of particles that disagree
  size_t pieces = 0;     // the pieces they were cut into
};

/// For each periodic path (period_of its mesh and kind > 0), the particles it passes over:
/// those of the same mesh and period whose middle lies within 1 px of it and whose direction
/// is within opt.similar_direction_deg of the path's, or of its reverse. Each is a knot at the arc length where its beginning projects
/// onto the path, with its phase read along the path (a particle running against the path
/// reads its phase negated: the patterns are symmetric, a dash centred on phase 0, a sine
/// odd about it). §6.5 (knot_phases) on the knots gives the path's phase, linear in arc
/// length between knots and advancing by arc length beyond them; the particles take their
/// phase back from it (each from the first path that met it). Sets Path::phase.
/// Non-stretching, an open path whose knots fall in runs that disagree by more than P/8 (the
/// former paths they were drawn on had other patterns) is cut between the runs into pieces,
/// in its place and in order, each with its own pattern: its dashes stay where each was
/// drawn (docs/accuracy.md, "Coherence"). only (one flag per path): when given, the paths
/// not flagged are left as they are.
PathPhaseStats path_phase(std::vector<Path>& paths, std::vector<Particle>& particles,
                          const PeriodOf& period_of, const StrokePhaseOptions& sp,
                          const ParticleOptions& opt = {}, const std::vector<uint8_t>* only = nullptr);

}  // namespace inkline
