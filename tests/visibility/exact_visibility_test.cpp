// Exact visibility against analytic outlines (sphere, two spheres, torus: within 0.05 px)
// and against the ID-image method on a real mesh.
#include "visibility/exact_visibility.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glm/gtc/constants.hpp>

#include "core/math.h"
#include "export/svg_diff.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "scene/build_geometry.h"
#include "scene/procedural_mesh.h"
#include "silhouette/detect_edges.h"

using namespace inkline;

namespace {

constexpr double kAnalyticTolPx = 0.05;  // the bound on exact vs analytic outline

MeshGeometry geometry_of(const Mesh& m) {
  MeshGeometry g;
  append_geometry(g, m, glm::dmat4(1.0), 0);
  return g;
}

std::vector<Segment> exact_segments(const MeshGeometry& g, Camera cam) {
  cam = with_scene_depth_range(cam, g);
  return exact_visibility(g, cam, detect_edges(g, cam).features);
}

// Points along every segment (ends and 8 interior points).
std::vector<glm::dvec2> samples(const std::vector<Segment>& segs) {
  std::vector<glm::dvec2> p;
  for (const Segment& s : segs)
    for (int k = 0; k <= 9; ++k) p.push_back(s.a + (s.b - s.a) * (k / 9.0));
  return p;
}

double total_length(const std::vector<Segment>& segs) {
  double L = 0;
  for (const Segment& s : segs) L += glm::length(s.b - s.a);
  return L;
}

// A closed curve in image space, as a fine polyline.
double distance_to(const std::vector<glm::dvec2>& curve, glm::dvec2 p) {
  double best = INFINITY;
  for (size_t i = 0; i < curve.size(); ++i) {
    const glm::dvec2 a = curve[i], b = curve[(i + 1) % curve.size()], d = b - a;
    const double u = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
    best = std::min(best, glm::length(p - (a + d * u)));
  }
  return best;
}

Camera ortho_camera(glm::dvec3 eye, int size, double height) {
  Camera cam;
  cam.eye = eye;
  cam.target = glm::dvec3(0.0);
  cam.up = {0, 0, 1};
  cam.orthographic = true;
  cam.ortho_height = height;
  cam.width = cam.height = size;
  return cam;
}

}  // namespace

TEST(exact_visibility, sphere_outline_is_the_analytic_circle) {
  const MeshGeometry g = geometry_of(make_uv_sphere(0.5, 256, 128));
  Camera cam;  // eye (2.5, -2.5, 1.8) looking at the centre: the outline is a circle
  cam.width = cam.height = 512;
  const std::vector<Segment> segs = exact_segments(g, cam);
  const double d = glm::length(cam.eye - cam.target);
  const double R = std::tan(std::asin(0.5 / d)) / std::tan(glm::radians(cam.fovy_deg) / 2) * 256.0;
  ASSERT_GT(segs.size(), 200u);
  for (glm::dvec2 p : samples(segs))
    ASSERT_NEAR(glm::length(p - glm::dvec2(256.0)), R, kAnalyticTolPx) << p.x << "," << p.y;
  // All of the circle is drawn (chords of a polygon are a little shorter than the arc).
  EXPECT_NEAR(total_length(segs), 2 * kPi * R, 0.01 * 2 * kPi * R);
  for (const Segment& s : segs) EXPECT_EQ(s.kind, EdgeKind::Silhouette);
}

TEST(exact_visibility, two_spheres_front_hides_back_outline) {
  Mesh m = make_uv_sphere(0.4, 256, 128);
  append_mesh(m, make_uv_sphere(0.4, 256, 128), 1.0, OpenMesh::Vec3d(0.45, 1.0, 0.0));
  const MeshGeometry g = geometry_of(m);
  const int N = 512;
  const double H = 2.4;  // world units seen vertically
  const Camera cam = ortho_camera({0, -5, 0}, N, H);
  const std::vector<Segment> segs = exact_segments(g, cam);
  const double px = N / H, r = 0.4 * px;
  const glm::dvec2 ca(256.0, 256.0), cb(256.0 + 0.45 * px, 256.0);
  double on_b = 0;
  for (const Segment& s : segs)
    for (int k = 0; k <= 9; ++k) {
      const glm::dvec2 p = s.a + (s.b - s.a) * (k / 9.0);
      const double da = glm::length(p - ca), db = glm::length(p - cb);
      if (std::abs(da - r) <= kAnalyticTolPx) continue;  // the front sphere's outline
      ASSERT_NEAR(db, r, kAnalyticTolPx) << p.x << "," << p.y;
      ASSERT_GE(da, r - kAnalyticTolPx) << "a back outline point inside the front disk";
    }
  for (const Segment& s : segs)
    if (std::abs(glm::length((s.a + s.b) * 0.5 - ca) - r) > 1.0) on_b += glm::length(s.b - s.a);
  // Visible arc of B: outside disk A. The circles meet where |p - ca| = r on circle B:
  // the arc of B inside A spans 2 phi at cb, cos(phi) = (d / 2) / r.
  const double dist = 0.45 * px, phi = std::acos(dist / 2 / r);
  const double visible_b = (2 * kPi - 2 * phi) * r;
  EXPECT_NEAR(on_b, visible_b, 0.01 * visible_b + 2.0);
  EXPECT_NEAR(total_length(segs) - on_b, 2 * kPi * r, 0.01 * 2 * kPi * r);
}

TEST(exact_visibility, tilted_torus_outline_is_offset_of_projected_centre_circle) {
  const double R = 0.35, r = 0.15, tilt = glm::radians(40.0);
  const MeshGeometry g = geometry_of(make_torus(R, r, 384, 192));
  const Camera cam0 = ortho_camera({0, -4 * std::sin(tilt), 4 * std::cos(tilt)}, 256, 1.2);
  const Camera cam = with_scene_depth_range(cam0, g);
  const std::vector<Segment> segs = exact_visibility(g, cam, detect_edges(g, cam).features);
  // Orthographic: the outline of a tube of radius r is the offset by r of its centre curve's
  // projection (an ellipse; the offset has no swallowtail at this tilt).
  std::vector<glm::dvec2> ellipse;
  const glm::dmat4 vp = cam.view_projection();
  for (int i = 0; i < 20000; ++i) {
    const double a = 2 * kPi * i / 20000;
    ellipse.push_back(glm::dvec2(project_to_image(vp, {R * std::cos(a), R * std::sin(a), 0}, 256, 256)));
  }
  const double r_px = r * 256 / 1.2;
  ASSERT_GT(segs.size(), 300u);
  double outer = 0;
  for (const Segment& s : segs) {
    for (int k = 0; k <= 9; ++k) {
      const glm::dvec2 p = s.a + (s.b - s.a) * (k / 9.0);
      ASSERT_NEAR(distance_to(ellipse, p), r_px, kAnalyticTolPx) << p.x << "," << p.y;
    }
    if (glm::length((s.a + s.b) * 0.5 - glm::dvec2(128.0)) > (R * 256 / 1.2)) outer += glm::length(s.b - s.a);
  }
  // The outer offset is wholly visible; the inner one in part.
  double outer_len = 0;
  for (size_t i = 0; i < ellipse.size(); ++i)
    outer_len += glm::length(ellipse[(i + 1) % ellipse.size()] - ellipse[i]);
  outer_len += 2 * kPi * r_px;  // offset curve of a convex curve: L + 2πr
  EXPECT_NEAR(outer, outer_len, 0.01 * outer_len);
  EXPECT_GT(total_length(segs), outer_len * 1.2);  // some of the inner outline is drawn
}

TEST(exact_visibility, deterministic_and_segments_lie_on_their_edges) {
  const MeshGeometry g = geometry_of(make_torus());
  Camera cam;
  cam = with_scene_depth_range(cam, g);
  const auto features = detect_edges(g, cam).features;
  const std::vector<Segment> a = exact_visibility(g, cam, features);
  const std::vector<Segment> b = exact_visibility(g, cam, features);
  ASSERT_EQ(a.size(), b.size());
  const glm::dmat4 vp = cam.view_projection();
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].a, b[i].a);
    EXPECT_EQ(a[i].b, b[i].b);
    const MeshEdge& e = g.edges[a[i].edge];
    for (auto [p, t] : {std::pair{a[i].a, a[i].ta}, std::pair{a[i].b, a[i].tb}}) {
      const glm::dvec3 w = glm::mix(g.positions[e.v0], g.positions[e.v1], t);
      EXPECT_LT(glm::length(glm::dvec2(project_to_image(vp, w, cam.width, cam.height)) - p), 1e-6);
    }
    EXPECT_LE(a[i].ta, a[i].tb);
  }
}

TEST(exact_visibility, cube_hides_its_back_edges) {
  // A cube seen from a corner direction: 6 silhouette edges + 3 front creases visible
  // whole; the 3 back creases (not front-facing) are not features at all.
  const MeshGeometry g = geometry_of(make_cube(1.0));
  Camera cam;
  cam.eye = {3, -3, 3};
  cam = with_scene_depth_range(cam, g);
  const auto det = detect_edges(g, cam);
  const std::vector<Segment> segs = exact_visibility(g, cam, det.features);
  // Every visible piece is a whole mesh edge or a piece of one; silhouettes all visible.
  double sil_t = 0;
  for (const Segment& s : segs)
    if (s.kind == EdgeKind::Silhouette) sil_t += s.tb - s.ta;
  EXPECT_EQ(det.silhouette, 6u);
  EXPECT_NEAR(sil_t, 6.0, 1e-9);
}

TEST(exact_visibility, matches_id_image_at_id_scale_4_on_triceratops) {
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  Scene s;
  s.source = file;
  s.meshes.push_back(fitted_mesh(file));
  s.camera_given = true;
  const PreparedScene scene = prepare_scene(s);
  FrameOptions ex, id4;
  ex.visibility_mode = VisibilityMode::Exact;
  id4.id_scale = 4;
  auto lines = [](const std::vector<Segment>& segs) {
    std::vector<std::vector<glm::dvec2>> l;
    for (const Segment& sg : segs) l.push_back({sg.a, sg.b});
    return l;
  };
  SceneRenderers renderers(scene.geometry, id4);
  const auto a = lines(render_frame(scene.geometry, scene.camera, id4, renderers).segments);
  const auto b = lines(render_frame(scene.geometry, scene.camera, ex, renderers).segments);
  const DiffResult d = diff_polylines(a, b, {1.0});
  EXPECT_GE(d.f1, 0.99) << "precision " << d.precision << " recall " << d.recall;
}
