#pragma once
// Parasites (Bourdev §7.2; hybrid paper §5.2, Figure 4b generalized): a segment or a path
// lying wholly within a pen's reach of longer ones adds no line of its own, only a
// thickening of theirs and, once linked, zig-zags. They are eliminated, longest kept first,
// so every eliminated point stays within reach of what is drawn, whatever the angles (which
// Figure 4b's "nearly parallel" test cannot tell for pieces a pixel or two long).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/path.h"
#include "core/segment.h"

namespace inkline {

struct AbsorbedSegments {
  std::vector<Segment> segments;  // survivors, in input order
  size_t absorbed = 0;            // segments eliminated as parasites
};

/// Before linking. Visits the segments longest first (ties: lower index first) and
/// eliminates each one every point of which projects onto a segment kept before it, of the
/// same scene mesh (edge_mesh[segment.edge]; 0 when out of range), at most reach_px from
/// it; the others are kept. Projecting onto (no round ends) keeps the pieces of a line that
/// lie between two others on it: they continue the line, and linking needs them.
/// reach_px <= 0 keeps everything. Decided per kept segment on the exact interval of the
/// segment inside the rectangle beside the kept one (no sampling).
AbsorbedSegments absorb_parasites(std::vector<Segment> segments,
                                  const std::vector<uint32_t>& edge_mesh, double reach_px);

/// After linking: the same for whole paths (longest first, ties: lower index), with round
/// ends: a path every point of which lies within reach_px of paths kept before it, of the
/// same mesh, is removed. Returns how many were; the others keep their order.
size_t absorb_parasite_paths(std::vector<Path>& paths, double reach_px);

}  // namespace inkline
