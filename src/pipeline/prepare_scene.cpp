#include "pipeline/prepare_scene.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "core/tolerances.h"

#include "core/errors.h"
#include "pipeline/stats.h"
#include "scene/build_geometry.h"
#include "scene/load_mesh.h"

namespace inkline {

Camera frame_bounds(const Camera& base, glm::dvec3 lo, glm::dvec3 hi) {
  Camera cam = base;
  const glm::dvec3 centre = (lo + hi) * 0.5;
  const double radius = std::max(glm::length(hi - lo) * 0.5, tol::kMinBoundsRadius);
  const double fovy = radians(cam.fovy_deg);
  const double fovx = 2.0 * std::atan(std::tan(fovy / 2.0) * cam.width / cam.height);
  const double half = std::min(fovy, fovx) / 2.0;
  const glm::dvec3 dir = glm::normalize(Camera{}.eye - Camera{}.target);
  cam.target = centre;
  cam.up = {0.0, 0.0, 1.0};
  cam.eye = centre + dir * (radius / std::sin(half));
  cam.ortho_height = 2.0 * radius * std::max(1.0, double(cam.height) / cam.width);
  return cam;
}

Camera with_scene_depth_range(const Camera& cam, const MeshGeometry& g) {
  const glm::dvec3 centre = (g.bbox_min + g.bbox_max) * 0.5;
  return with_depth_range(cam, centre, glm::length(g.bbox_max - g.bbox_min) * 0.5);
}

PreparedScene prepare_scene(const Scene& scene) {
  Timer timer;
  PreparedScene out;
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const SceneMesh& sm = scene.meshes[i];
    LoadedMesh loaded = load_mesh(sm.file);
    out.faces_in_files += loaded.report.faces_in_file;
    out.degenerate_faces += loaded.report.degenerate_faces;
    out.non_manifold_faces += loaded.report.non_manifold_faces;
    const glm::dmat4 to_world = sm.fit ? sm.transform * fit_transform(loaded.mesh) : sm.transform;
    append_geometry(out.geometry, loaded.mesh, to_world, uint32_t(i));
  }
  if (out.geometry.n_faces() == 0)
    throw InputError(scene.source, "nothing to draw: the scene has no (non-degenerate) faces");
  for (const auto& p : out.geometry.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(scene.source, "a mesh transform makes coordinates non-finite");

  out.camera = scene.camera_given ? scene.camera
                                  : frame_bounds(scene.camera, out.geometry.bbox_min,
                                                 out.geometry.bbox_max);
  out.camera = with_scene_depth_range(out.camera, out.geometry);
  out.load_ms = timer.ms();
  return out;
}

}  // namespace inkline
