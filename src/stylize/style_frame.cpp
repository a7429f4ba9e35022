#include "stylize/style_frame.h"

#include <algorithm>
#include <limits>

#include "core/tolerances.h"

namespace inkline {

StyleFrame style_frame(const MeshGeometry& g, const Camera& cam) {
  StyleFrame out;
  uint32_t n_meshes = 0;
  for (uint32_t m : g.face_mesh) n_meshes = std::max(n_meshes, m + 1);
  if (g.face_mesh.size() != g.faces.size()) n_meshes = g.faces.empty() ? 0 : 1;

  // Which mesh each vertex belongs to (by its faces).
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> vertex_mesh(g.positions.size(), kNone);
  for (size_t f = 0; f < g.faces.size(); ++f) {
    const uint32_t m = f < g.face_mesh.size() ? g.face_mesh[f] : 0;
    for (int k = 0; k < 3; ++k) vertex_mesh[g.faces[f][k]] = m;
  }

  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<glm::dvec3> lo(n_meshes, glm::dvec3(kInf)), hi(n_meshes, glm::dvec3(-kInf));
  out.meshes.assign(n_meshes, MeshCue{kInf, -kInf, 0.0});
  const glm::dmat4 vp = cam.view_projection();
  for (size_t v = 0; v < g.positions.size(); ++v) {
    const uint32_t m = vertex_mesh[v];
    if (m == kNone) continue;
    lo[m] = glm::min(lo[m], g.positions[v]);
    hi[m] = glm::max(hi[m], g.positions[v]);
    const glm::dvec4 c = vp * glm::dvec4(g.positions[v], 1.0);
    if (c.w <= tol::kMinClipW) continue;  // at or behind the eye
    const double z = c.z / c.w;
    out.meshes[m].z_min = std::min(out.meshes[m].z_min, z);
    out.meshes[m].z_max = std::max(out.meshes[m].z_max, z);
  }

  // Screen length of a short object-space step across the view at the mesh origin.
  const glm::dvec3 right = glm::normalize(glm::cross(cam.view_dir(), cam.up));
  for (uint32_t m = 0; m < n_meshes; ++m) {
    MeshCue& c = out.meshes[m];
    if (c.z_min > c.z_max) c.z_min = c.z_max = 0.0;  // nothing in front of the eye
    if (lo[m].x > hi[m].x) continue;
    const glm::dvec3 origin = (lo[m] + hi[m]) * 0.5;
    const double step = std::max(glm::length(hi[m] - lo[m]), 1.0) * tol::kCueStepFraction;  // [world units]
    const glm::dvec4 a = vp * glm::dvec4(origin, 1.0), b = vp * glm::dvec4(origin + right * step, 1.0);
    if (a.w <= tol::kMinClipW || b.w <= tol::kMinClipW) continue;
    const glm::dvec3 pa = clip_to_image(a, cam.width, cam.height);
    const glm::dvec3 pb = clip_to_image(b, cam.width, cam.height);
    c.px_per_unit = glm::length(glm::dvec2(pb) - glm::dvec2(pa)) / step;
  }
  return out;
}

}  // namespace inkline
