#include "pipeline/prepare_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/math.h"
#include "core/tolerances.h"

#include "core/errors.h"
#include "pipeline/stats.h"
#include "scene/build_geometry.h"
#include "scene/load_mesh.h"
#include "scene/paper.h"
#include "scene/resolve_page.h"
#include "scene/procedural_mesh.h"

namespace inkline {
namespace {

/// Rounds of aiming and placing frame_outline takes (perspective: the outline's size is
/// nearly inverse to the distance, so each round leaves a small fraction of the error).
constexpr int kOutlineRounds = 6;

// A scene mesh as loaded: from its file, or made in code (a wave at t = 0: what a still
// draws and what a sequence deforms from).
// Plain data (load_mesh_soup): OpenMesh's half-edges only while loading needs them.
LoadedSoup load_scene_mesh(const SceneMesh& sm) {
  if (sm.procedural != "wave") return load_mesh_soup(sm.file);
  LoadedSoup out{soup_of(make_wave(sm.wave, 0.0)), {}};
  out.report.faces_in_file = out.soup.n_faces();
  return out;
}

// When a true-scale drawing does not fit its image: what it needs, in mm; else "".
std::string off_page_warning(const Scene& scene, const Camera& cam, const MeshGeometry& g) {
  const glm::dmat4 vp = cam.view_projection();
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (const glm::dvec3& p : g.positions) {
    const glm::dvec3 q = project_to_image(vp, p, cam.width, cam.height);
    lo = glm::min(lo, glm::dvec2(q)), hi = glm::max(hi, glm::dvec2(q));
  }
  const double slack = tol::kPageFitSlackPx;
  if (lo.x >= -slack && lo.y >= -slack && hi.x <= cam.width + slack && hi.y <= cam.height + slack) return "";
  const double mm = scene.frame.mm_per_px;
  const PageOptions& page = scene.frame.page;
  auto size = [](double w, double h) {  // "500.0 × 500.0 mm"; far past any paper, in 3 digits
    char buf[96];
    if (w < 1e6 && h < 1e6) std::snprintf(buf, sizeof buf, "%.1f × %.1f mm", w, h);
    else std::snprintf(buf, sizeof buf, "%.3g × %.3g mm", w, h);
    return std::string(buf);
  };
  return "at " + scale_text(page.scale) + " the drawing is " + size((hi.x - lo.x) * mm, (hi.y - lo.y) * mm) +
         " and the " + (page.name.empty() ? "image is " : "printable area is ") + size(cam.width * mm, cam.height * mm) +
         ": parts of it fall off (a smaller scale or a larger page fits it, or --fit-page without --scale)";
}

// The sheet's four views, each framed in its quarter of the image; the three orthographic
// ones share the largest view height they need (or the true scale's), so that they are at
// one scale and line up across the quarters.
std::vector<SheetView> sheet_views(const Scene& scene, const MeshGeometry& g) {
  Camera base = scene.camera;
  base.width = std::max(1, base.width / 2), base.height = std::max(1, base.height / 2);
  const glm::dvec2 spare = (glm::dvec2(scene.camera.width, scene.camera.height) - 2.0 * glm::dvec2(base.width, base.height)) * 0.5;
  std::vector<SheetView> views;
  double height = 0.0;
  for (const SheetCell& c : sheet_cells(scene.sheet_first_angle)) {
    SheetView v;
    v.view = c.view;
    v.camera = frame_outline(view_camera(base, c.view), g);
    v.offset_px = scene.frame.page.offset_px + spare + glm::dvec2(c.column * base.width, c.row * base.height);
    if (c.view != "iso") height = std::max(height, v.camera.ortho_height);
    views.push_back(v);
  }
  if (scene.true_scale) height = base.height * scene.frame.mm_per_px / (scene.frame.page.unit_mm * scene.frame.page.scale);
  for (SheetView& v : views) {
    if (v.view != "iso") v.camera.ortho_height = height;
    v.camera = with_scene_depth_range(v.camera, g);
  }
  return views;
}

}  // namespace

Camera frame_sphere(const Camera& base, glm::dvec3 centre, double radius) {
  Camera cam = base;
  radius = std::max(radius, tol::kMinBoundsRadius);
  const double fovy = radians(cam.fovy_deg);
  const double fovx = 2.0 * std::atan(std::tan(fovy / 2.0) * cam.width / cam.height);
  const double half = std::min(fovy, fovx) / 2.0;
  const glm::dvec3 dir = glm::normalize(base.eye - base.target);
  cam.target = centre;
  cam.eye = centre + dir * (radius / std::sin(half));
  cam.ortho_height = 2.0 * radius * std::max(1.0, double(cam.height) / cam.width);
  return cam;
}

Camera frame_bounds(const Camera& base, glm::dvec3 lo, glm::dvec3 hi) {
  return frame_sphere(base, (lo + hi) * 0.5, glm::length(hi - lo) * 0.5);
}

Camera frame_outline(const Camera& base, const MeshGeometry& g) {
  Camera cam = frame_bounds(base, g.bbox_min, g.bbox_max);
  const glm::dvec3 centre = (g.bbox_min + g.bbox_max) * 0.5;
  const double radius = glm::length(g.bbox_max - g.bbox_min) * 0.5;
  const double fill = 1.0 - 2.0 * kAutoFrameMargin;  // of [-1, 1] in NDC, each way
  // Each round: aim at the projected outline's centre and scale the distance (or the
  // orthographic height) by how much the outline overfills; perspective converges in a few.
  for (int round = 0; round < kOutlineRounds; ++round) {
    const Camera c = with_depth_range(cam, centre, radius);
    const glm::dmat4 vp = c.view_projection();
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (const glm::dvec3& p : g.positions) {
      const glm::dvec4 q = vp * glm::dvec4(p, 1.0);
      if (q.w <= tol::kMinClipW) continue;
      const glm::dvec2 ndc(q.x / q.w, q.y / q.w);
      lo = glm::min(lo, ndc), hi = glm::max(hi, ndc);
    }
    const glm::dvec2 mid = (lo + hi) * 0.5, half_extent = (hi - lo) * 0.5;
    const double over = std::max(half_extent.x, half_extent.y) / fill;
    if (!(over > 0.0) || !std::isfinite(over)) return cam;  // an outline that is a point
    const glm::dvec3 view = cam.view_dir(), right = glm::normalize(glm::cross(view, cam.up));
    const glm::dvec3 up = glm::cross(right, view);
    if (cam.orthographic) {
      const double h = cam.ortho_height / 2.0, w = h * cam.width / cam.height;
      const glm::dvec3 shift = right * (mid.x * w) + up * (mid.y * h);
      cam.eye += shift, cam.target += shift;
      cam.ortho_height *= over;
      continue;
    }
    const double d = glm::length(cam.target - cam.eye);
    const double ty = std::tan(radians(cam.fovy_deg) / 2.0), tx = ty * cam.width / cam.height;
    const glm::dvec3 shift = right * (mid.x * tx * d) + up * (mid.y * ty * d);
    cam.target += shift;
    cam.eye = cam.target - view * (d * over);
  }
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
    LoadedSoup loaded = load_scene_mesh(sm);
    out.faces_in_files += loaded.report.faces_in_file;
    out.degenerate_faces += loaded.report.degenerate_faces;
    out.non_manifold_faces += loaded.report.non_manifold_faces;
    out.bad_index_faces += loaded.report.bad_index_faces;
    out.too_few_corners_faces += loaded.report.too_few_corners_faces;
    out.repeated_vertex_faces += loaded.report.repeated_vertex_faces;
    const glm::dmat4 to_world = sm.fit ? sm.transform * fit_transform(loaded.soup) : sm.transform;
    if (sm.procedural == "wave")  // re-made at each frame's time (scene_shape.h)
      out.deforming.push_back({uint32_t(i), uint32_t(out.geometry.positions.size()), to_world, sm.wave});
    // The edge index (the edges around each vertex, by sharpness) serves the randomized
    // silhouette search alone: a mesh of a million faces loads 0.1 s sooner without it.
    append_geometry(out.geometry, std::move(loaded.soup), to_world, uint32_t(i),
                    scene.frame.detect.method == DetectMethod::Random);
  }
  if (out.geometry.n_faces() == 0)
    throw InputError(scene.source, "nothing to draw: the scene has no (non-degenerate) faces");
  for (const auto& p : out.geometry.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(scene.source, "a mesh transform makes coordinates non-finite");

  out.camera = scene.camera_given ? scene.camera : frame_outline(scene.camera, out.geometry);
  if (scene.true_scale) {  // centred, not zoomed: the view's height is the scale's
    out.camera.ortho_height = scene.camera.ortho_height;
    if (std::string w = off_page_warning(scene, with_scene_depth_range(out.camera, out.geometry), out.geometry); !w.empty())
      out.warnings.push_back(std::move(w));
  }
  out.camera = with_scene_depth_range(out.camera, out.geometry);
  if (scene.sheet) out.sheet = sheet_views(scene, out.geometry);
  if (const std::string problem = camera_problem(out.camera); !problem.empty())
    throw InputError(scene.source, (scene.camera_given ? "the camera: " : "the automatic camera: ") + problem);
  out.load_ms = timer.ms();
  return out;
}

}  // namespace inkline
