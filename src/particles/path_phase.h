#pragma once
// The phase of the frame's linked paths from the particles they pass over: how the particles
// (Bourdev §6) give their phase to the paths overlap correction and linking made (hybrid §5),
// so that one pipeline makes the geometry and the particles carry its pattern in time.
#include <cstddef>
#include <vector>

#include "core/path.h"
#include "options/particle_options.h"
#include "particles/cover_particles.h"
#include "particles/stroke_phase.h"

namespace inkline {

struct PathPhaseStats {
  size_t claimed = 0;  // particles that gave their phase to a path and took its phase back
};

/// For each periodic path (period_of its mesh and kind > 0), the particles it passes over:
/// those of the same mesh and period whose middle lies within 1 px of it and whose direction
/// is within opt.similar_direction_deg of the path's, or of its reverse. Each is a knot at the arc length where its beginning projects
/// onto the path, with its phase read along the path (a particle running against the path
/// reads its phase negated: the patterns are symmetric, a dash centred on phase 0, a sine
/// odd about it). §6.5 (knot_phases) on the knots gives the path's phase, linear in arc
/// length between knots and advancing by arc length beyond them; the particles take their
/// phase back from it (each from the first path that met it). Sets Path::phase.
PathPhaseStats path_phase(std::vector<Path>& paths, std::vector<Particle>& particles,
                          const PeriodOf& period_of, const StrokePhaseOptions& sp,
                          const ParticleOptions& opt = {});

}  // namespace inkline
