#include "silhouette/detect_edges.h"

#include <cmath>

#include "core/math.h"

namespace inkline {

DetectedEdges detect_edges(const MeshGeometry& g, const Camera& cam, const DetectOptions& opt) {
  // Which faces face the camera.
  std::vector<uint8_t> front(g.n_faces());
  for (size_t f = 0; f < g.n_faces(); ++f)
    front[f] = is_front_facing(cam, g.face_normals[f], g.positions[g.faces[f][0]]);

  const double crease_cos = std::cos(radians(opt.crease_angle_deg));
  DetectedEdges out;
  for (size_t i = 0; i < g.n_edges(); ++i) {
    const MeshEdge& e = g.edges[i];
    EdgeKind kind = EdgeKind::None;
    if (e.f1 == MeshEdge::kNoFace) {
      kind = EdgeKind::Border;
      ++out.border;
    } else if (front[e.f0] != front[e.f1]) {
      kind = EdgeKind::Silhouette;
      ++out.silhouette;
    } else if (front[e.f0] && e.normal_cos < crease_cos) {
      kind = EdgeKind::Crease;
      ++out.crease;
    }
    if (any(kind & opt.kinds)) out.features.push_back({uint32_t(i), kind});
  }
  return out;
}

}  // namespace inkline
