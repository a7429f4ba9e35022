#pragma once
// Updating stroke phases (Bourdev §6.2): the phase each particle of this frame starts from.
#include <cstddef>
#include <vector>

#include "options/particle_options.h"
#include "particles/cover_particles.h"
#include "particles/particles.h"
#include "raster/id_image.h"

namespace inkline {

struct PropagatedPhases {
  size_t carried = 0;     // particles whose edge kept its phase from the frame before
  size_t propagated = 0;  // particles whose edge received phases from former silhouette edges
  size_t searches = 0, found = 0;  // former particles that searched for a successor, found one
};

/// Sets has_phase, phase and source of every periodic particle of cover from the frame
/// before (previous). PhaseCarry::Image: from the nearest former particle on screen (to the
/// particle's beginning; same mesh and period, direction within opt.similar_direction_deg
/// either way, within opt.search_px), its phase at that point, read negated when the two run
/// opposite ways (the patterns are symmetric about phase 0). PhaseCarry::Edge: an edge that was drawn then keeps the phase stored on it (at its
/// beginning; measured in the same direction and period), evaluated at the particle's
/// beginning. A particle of the frame before whose edge is not drawn now passes its phase to
/// a successor: the first particle met in img along the perpendicular from its middle
/// (nearest first, to either side, up to opt.search_px) that is of the same mesh and kind,
/// has a similar direction (opt.similar_direction_deg) and no phase of its own. The phase at
/// the middle is handed to the point met; all suggestions an edge receives are averaged
/// (§5) at its beginning. Edges that receive none stay undefined.
/// img may be null (exact visibility): no successor is searched for then.
PropagatedPhases propagate_phase(ParticleCover& cover, const IdImage* img,
                                 const ParticleState& previous, const ParticleOptions& opt = {});

}  // namespace inkline
