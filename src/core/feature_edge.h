#pragma once
// A mesh edge classified as a feature line in this frame.
#include <cstdint>

#include "core/edge_kind.h"

namespace inkline {

struct FeatureEdge {
  uint32_t edge = 0;                // index into MeshGeometry::edges
  EdgeKind kind = EdgeKind::None;   // exactly one bit
};

}  // namespace inkline
