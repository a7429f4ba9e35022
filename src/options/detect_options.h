#pragma once
// Options of edge classification (src/silhouette/).
#include "core/edge_kind.h"

namespace inkline {

struct DetectOptions {
  EdgeKind kinds = EdgeKind::All;  // kinds returned as features (all kinds are counted)
  double crease_angle_deg = 60.0;  // normals differing by more than this make a crease [degrees]
};

}  // namespace inkline
