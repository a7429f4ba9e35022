#pragma once
// Linking segments found in object space (exact visibility): chains of the segments as they
// are, no end moved (docs/pipeline.md, "Linking exact segments").
#include <vector>

#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"

namespace inkline {

/// Chains segments whose ends meet: at a mesh vertex (an end whose edge parameter is 0 or 1
/// faces v0 or v1 of its edge) or at one and the same point (coordinates equal to the bit).
/// Where exactly two ends of one scene mesh meet, the curve goes on through a corner of the
/// drawing: they are joined whatever the angle (two path ends at one point would break a
/// stroke's taper or dash pattern there for nothing). Where more meet, the ends are paired
/// smoothest first: every pair of ends of different segments, by the angle θ between the
/// directions of travel out of one and into the other, is taken when both ends are still
/// free and θ < max_angle_deg (θmax); ties go to the lower segment indices. Ends left over
/// stay path ends. Nothing is merged,
/// moved or dropped: every point of a path is an end of a segment as found, so a path is as
/// exact as its segments. Unless join_kinds, only ends of segments of the same kind meet, so
/// that each path holds one kind of line. Paths as assemble_paths gives them; deterministic.
std::vector<Path> chain_segments(const std::vector<Segment>& segments, const MeshGeometry& g,
                                 double max_angle_deg = 45.0, bool join_kinds = false);

}  // namespace inkline
