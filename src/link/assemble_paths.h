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
/// via (empty, or one entry per segment end like links): when via[2 i + e] has_via, the
/// path passes through via[2 i + e].point right next to end e of segment i, on the way to
/// or from its partner (the end extended to its edge's end; see link_segments).
struct LinkVia {
  bool has_via = false;
  glm::dvec2 point{0.0};  // [output px]
  double depth = 0.0;     // NDC depth at point
};
std::vector<Path> assemble_paths(const std::vector<Segment>& segs,
                                 const std::vector<SegmentEnd>& links,
                                 const std::vector<uint32_t>& edge_mesh,
                                 const std::vector<LinkVia>& via = {});

}  // namespace inkline
