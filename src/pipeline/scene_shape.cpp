#include "pipeline/scene_shape.h"

#include "animate/deform_geometry.h"
#include "scene/wave_surface.h"

namespace inkline {

double frame_time(const FrameRange& timeline, double fps, int frame) {
  return double(frame - timeline.first) / fps;
}

MeshGeometry shape_at(const PreparedScene& prepared, double t_s) {
  MeshGeometry g = prepared.geometry;
  if (prepared.deforming.empty() || t_s == 0.0) return g;  // prepared is made at t = 0
  std::vector<animate::MeshDeformation> d;
  for (const DeformingMesh& m : prepared.deforming) {
    std::vector<glm::dvec3> p = wave_positions(m.wave, t_s);
    for (glm::dvec3& v : p) v = glm::dvec3(m.to_world * glm::dvec4(v, 1.0));  // as append_geometry
    d.push_back({m.mesh, m.first_vertex, std::move(p)});
  }
  animate::deform_geometry(g, d);
  return g;
}

std::vector<animate::Sphere> spheres_over_time(const PreparedScene& prepared, size_t mesh_count) {
  std::vector<animate::Sphere> out = animate::mesh_spheres(prepared.geometry, mesh_count);
  for (const DeformingMesh& m : prepared.deforming) {
    if (m.mesh >= out.size()) continue;
    const double h = m.wave.size / 2.0, z = wave_height_bound(m.wave);
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 local(c & 1 ? h : -h, c & 2 ? h : -h, c & 4 ? z : -z);
      const glm::dvec3 p(m.to_world * glm::dvec4(local, 1.0));
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    out[m.mesh] = {(lo + hi) * 0.5, 0.5 * glm::length(hi - lo)};
  }
  return out;
}

}  // namespace inkline
