#pragma once
// Shared by both linking modes: from the links between segment ends to paths.
#include <cstdint>
#include <vector>

#include "core/path.h"
#include "core/segment.h"

namespace inkline {

/// One end of a segment: its index and which end (0 = a, 1 = b); seg < 0 for none.
struct SegmentEnd {
  int32_t seg = -1;
  uint8_t end = 0;
};

/// Follows the links (links[2 i + e] is the end linked to end e of segment i; links are
/// symmetric) into paths: first the open chains, each started at the free end of its
/// lowest-indexed end segment, then the cycles, each started at its lowest-indexed segment
/// and emitted as a closed path. Consecutive segments meeting exactly share one point; a gap
/// between them becomes a straight piece of the path. Every segment is in exactly one path.
/// A path's mesh is edge_mesh[edge] of its first segment (0 when edge_mesh lacks it).
std::vector<Path> assemble_paths(const std::vector<Segment>& segs,
                                 const std::vector<SegmentEnd>& links,
                                 const std::vector<uint32_t>& edge_mesh);

}  // namespace inkline
