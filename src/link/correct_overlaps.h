#pragma once
// Overlap correction of visible segments before linking (hybrid paper §5.2, Figure 4).
#include <cstddef>
#include <vector>

#include "core/segment.h"
#include "options/link_options.h"

namespace inkline {

struct CorrectedSegments {
  std::vector<Segment> segments;  // survivors, in input order, endpoints corrected
  size_t merged = 0;      // merges done: pairs whose overlapped endpoints met at their midpoint
  size_t eliminated = 0;  // segments removed (lying along a longer one, or of zero length)
};

/// Corrects overlaps between adjacent segments, i.e. pairs where one's edge is in the
/// other's `neighbours` (met on the perpendicular probes of visibility), whose lines make an
/// angle below opt.merge_angle_deg ("nearly parallel"):
/// - the shorter one's endpoints both project onto the longer one (closed range): the
///   shorter one is eliminated (Figure 4b);
/// - one endpoint of the shorter projects strictly inside the longer and the other beyond
///   one of its ends (they overlap at their ends): that endpoint and the longer one's
///   overlapped end both move to the midpoint between them (Figure 4a), so the two then
///   meet end to end; depth and edge parameter follow along each segment.
/// Projections are decided by exact predicates (geom/predicates.h) on the longer segment's
/// line. A pair is corrected only when the points moved or dropped lie within
/// opt.absorb_px of the other segment (no bound when it is 0). Passes repeat until nothing
/// changes. Zero-length segments are eliminated.
CorrectedSegments correct_overlaps(std::vector<Segment> segments, const LinkOptions& opt = {});

}  // namespace inkline
