#include "animate/deform_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace inkline::animate {

void deform_geometry(MeshGeometry& g, const std::vector<MeshDeformation>& deformations) {
  if (deformations.empty()) return;
  std::vector<bool> deformed;  // per scene mesh
  for (const MeshDeformation& d : deformations) {
    if (size_t(d.first_vertex) + d.positions.size() > g.positions.size())
      throw InternalError("inkline: a deformation reaches beyond the geometry's vertices");
    std::copy(d.positions.begin(), d.positions.end(), g.positions.begin() + d.first_vertex);
    if (d.mesh >= deformed.size()) deformed.resize(size_t(d.mesh) + 1, false);
    deformed[d.mesh] = true;
  }
  auto moved = [&](const std::vector<uint32_t>& mesh_of, size_t i) {
    const uint32_t m = i < mesh_of.size() ? mesh_of[i] : 0;
    return m < deformed.size() && deformed[m];
  };
  for (size_t f = 0; f < g.faces.size(); ++f) {
    if (!moved(g.face_mesh, f)) continue;
    const glm::uvec3& c = g.faces[f];
    const glm::dvec3 n = glm::cross(g.positions[c[1]] - g.positions[c[0]], g.positions[c[2]] - g.positions[c[0]]);
    const double len = glm::length(n);
    if (len > 0.0) g.face_normals[f] = n / len;
  }
  for (size_t e = 0; e < g.edges.size(); ++e) {
    MeshEdge& edge = g.edges[e];
    if (edge.f1 == MeshEdge::kNoFace || !moved(g.edge_mesh, e)) continue;
    edge.normal_cos = glm::dot(g.face_normals[edge.f0], g.face_normals[edge.f1]);
  }
  if (has_edge_index(g)) sort_by_sharpness(g);
  g.bbox_min = glm::dvec3(INFINITY);
  g.bbox_max = glm::dvec3(-INFINITY);
  for (const glm::dvec3& p : g.positions) g.bbox_min = glm::min(g.bbox_min, p), g.bbox_max = glm::max(g.bbox_max, p);
  if (g.positions.empty()) g.bbox_min = g.bbox_max = glm::dvec3(0.0);
}

}  // namespace inkline::animate
