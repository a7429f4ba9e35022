#include "visibility/visible_segments.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/math.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;
using namespace inkline::test;

namespace {


// Image-space circle that a sphere of radius r at distance d projects to, for a camera
// looking at its centre: radius = tan(asin(r / d)) / tan(fovy / 2) * H / 2.
double projected_radius(double r, double d, double fovy_deg, int height) {
  return std::tan(std::asin(r / d)) / std::tan(fovy_deg * kPi / 360.0) * height / 2.0;
}

// Share of the circle (c, radius) that lies within tol of some segment.
double circle_coverage(const std::vector<Segment>& segs, glm::dvec2 c, double radius, double tol) {
  const int n = 1440;
  int covered = 0;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    const glm::dvec2 p = c + radius * glm::dvec2(std::cos(a), std::sin(a));
    for (const auto& s : segs) {
      const glm::dvec2 d = s.b - s.a;
      const double t = glm::dot(d, d) > 0 ? std::clamp(glm::dot(p - s.a, d) / glm::dot(d, d), 0.0, 1.0) : 0.0;
      if (glm::length(s.a + d * t - p) <= tol) {
        ++covered;
        break;
      }
    }
  }
  return double(covered) / n;
}

std::vector<Segment> of_mesh(const FrameResult& r, const MeshGeometry& g, uint32_t mesh) {
  std::vector<Segment> out;
  for (const auto& s : r.segments)
    if (g.edge_mesh[s.edge] == mesh) out.push_back(s);
  return out;
}

}  // namespace

// The outline of a sphere lies on its projected circle within 1 px and covers >= 99% of it.
TEST(visible_segments, sphere_outline_is_its_projected_circle) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 128, 64)}});
  for (glm::dvec3 eye : {glm::dvec3(0, -3, 0), glm::dvec3(2, -1.5, 1.2), glm::dvec3(0.3, 0.2, 2.5)}) {
    const Camera cam = look_at(g, eye);
    const FrameResult r = render(g, cam);
    ASSERT_FALSE(r.segments.empty());
    const glm::dvec2 c(256.0, 256.0);
    const double radius = projected_radius(0.5, glm::length(eye), cam.fovy_deg, cam.height);
    for (const auto& s : r.segments)
      for (auto p : sample_segment(s.a, s.b, 0.5))
        ASSERT_NEAR(glm::length(p - c), radius, 1.0) << "eye " << eye.x << "," << eye.y << "," << eye.z;
    EXPECT_GE(circle_coverage(r.segments, c, radius, 1.0), 0.99);
    for (const auto& s : r.segments) EXPECT_EQ(s.kind, EdgeKind::Silhouette);
  }
}

// A sphere wholly behind a larger plane draws nothing.
TEST(visible_segments, sphere_behind_a_plane_draws_nothing) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 64, 32)},
                                      {make_plane(1.0, 1), 1.5, {0.0, 0.0, 1.0}}});
  const Camera cam = look_at(g, {0.0, 0.3, 4.0}, glm::dvec3(0.0));
  const FrameResult r = render(g, cam);
  EXPECT_TRUE(of_mesh(r, g, 0).empty());
  EXPECT_FALSE(of_mesh(r, g, 1).empty());  // the plane's border is in view and visible
}

// Two overlapping spheres: the part of the rear outline inside the front disc is absent,
// the rest present.
TEST(visible_segments, rear_sphere_outline_hidden_inside_front_disc) {
  // Front sphere at the origin, rear one further from the eye and to the side.
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 128, 64)},
                                      {make_uv_sphere(0.5, 128, 64), 1.0, {0.45, 1.0, 0.0}}});
  const Camera cam = look_at(g, {0.0, -4.0, 0.0}, glm::dvec3(0.0));
  const FrameResult r = render(g, cam);
  const glm::dmat4 vp = cam.view_projection();
  const glm::dvec2 front_c(project_to_image(vp, glm::dvec3(0.0), 512, 512));
  const double front_r = projected_radius(0.5, 4.0, cam.fovy_deg, 512);

  // No visible piece of the rear outline lies inside the front disc (1 px margin).
  const auto rear = of_mesh(r, g, 1);
  ASSERT_FALSE(rear.empty());
  double outside_len = 0.0;
  for (const auto& s : rear) {
    for (auto p : sample_segment(s.a, s.b, 0.5)) EXPECT_GT(glm::length(p - front_c), front_r - 1.0);
    outside_len += glm::length(s.b - s.a);
  }
  // The rest of the rear outline is present: its projected circle (perspective: the rear
  // sphere is an ellipse-like curve; measure against its own ID-free analytic samples).
  const glm::dvec3 rc(0.45, 1.0, 0.0);
  int expected = 0, found = 0;
  for (int i = 0; i < 720; ++i) {
    // Points of the rear sphere's silhouette: the circle of tangency seen from the eye.
    const glm::dvec3 to_eye = glm::normalize(cam.eye - rc);
    const double dist = glm::length(cam.eye - rc);
    const glm::dvec3 u = glm::normalize(glm::cross(to_eye, glm::dvec3(0, 0, 1)));
    const glm::dvec3 v = glm::cross(to_eye, u);
    const double a = 2 * kPi * i / 720;
    const double rr = 0.5 * std::sqrt(1 - 0.25 / (dist * dist));
    const glm::dvec3 p = rc + to_eye * (0.25 / dist) + rr * (std::cos(a) * u + std::sin(a) * v);
    const glm::dvec2 q(project_to_image(vp, p, 512, 512));
    if (glm::length(q - front_c) < front_r + 2.0) continue;  // hidden or at the boundary
    ++expected;
    for (const auto& s : rear) {
      const glm::dvec2 d = s.b - s.a;
      const double t = std::clamp(glm::dot(q - s.a, d) / std::max(glm::dot(d, d), 1e-12), 0.0, 1.0);
      if (glm::length(s.a + d * t - q) <= 1.0) {
        ++found;
        break;
      }
    }
  }
  ASSERT_GT(expected, 200);
  EXPECT_GE(double(found) / expected, 0.99);
}

// A torus seen at 30°: the inner silhouette shows only where it is not hidden. Each visible
// segment's 3D midpoint is checked against the analytic torus (the sight line must not pass
// through the tube), and the unhidden inner silhouette is found.
TEST(visible_segments, torus_inner_silhouette_only_where_unhidden) {
  const double R = 0.35, r = 0.15;
  const MeshGeometry g = geometry_of({{make_torus(R, r, 192, 64)}});
  const double elev = 30.0 * kPi / 180.0;
  const glm::dvec3 eye = 3.0 * glm::dvec3(0.0, -std::cos(elev), std::sin(elev));
  const Camera cam = look_at(g, eye);
  const FrameResult r3 = render(g, cam);
  ASSERT_FALSE(r3.segments.empty());

  // Depth inside the tube of a point (> 0 inside).
  auto inside = [&](glm::dvec3 p) {
    const double q = std::sqrt(p.x * p.x + p.y * p.y) - R;
    return r - std::sqrt(q * q + p.z * p.z);
  };
  auto occluded = [&](glm::dvec3 p) {  // the sight line passes well inside the tube
    const int n = 4000;
    for (int i = 1; i < n * 0.98; ++i)
      if (inside(eye + (p - eye) * (double(i) / n)) > 0.01) return true;
    return false;
  };
  int inner_visible = 0;
  for (const auto& s : r3.segments) {
    if (glm::length(s.b - s.a) < 2.0) continue;
    const MeshEdge& e = g.edges[s.edge];
    const double tm = 0.5 * (s.ta + s.tb);
    const glm::dvec3 p = g.positions[e.v0] + (g.positions[e.v1] - g.positions[e.v0]) * tm;
    EXPECT_FALSE(occluded(p)) << "a hidden piece of silhouette is drawn at t=" << tm;
    if (std::sqrt(p.x * p.x + p.y * p.y) < R) ++inner_visible;  // on the inner half
  }
  EXPECT_GT(inner_visible, 10);  // the visible inner arcs are drawn
}

// Segments carry what linking needs: depth, edge parameters, neighbours.
TEST(visible_segments, segments_record_neighbours_and_parameters) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 64, 32)}});
  const FrameResult r = render(g, look_at(g, {0, -3, 0}));
  std::map<uint32_t, std::set<uint32_t>> met;  // edge -> neighbours, made symmetric
  for (const auto& s : r.segments) {
    EXPECT_GE(s.ta, 0.0);
    EXPECT_LE(s.tb, 1.0);
    EXPECT_LT(s.ta, s.tb);
    EXPECT_GT(s.za, -1.0);
    EXPECT_LT(s.za, 1.0);
    for (uint32_t n : s.neighbours) {
      EXPECT_NE(n, s.edge);
      met[s.edge].insert(n);
      met[n].insert(s.edge);
    }
  }
  // Along a closed outline, adjacent edges share the pixel at their common vertex, so one of
  // each adjacent pair meets the other on its probes: every segment has a neighbour.
  for (const auto& s : r.segments) EXPECT_FALSE(met[s.edge].empty()) << "edge " << s.edge;
}

// Known counts on the triceratops at the foundation camera (deterministic on Mesa 22.3).
TEST(visible_segments, triceratops_known_counts) {
  auto g = sample_geometry("triceratops");
  if (!g) GTEST_SKIP() << "samples/meshes/triceratops.off missing: run samples/fetch-meshes.sh";
  const FrameResult r = render(*g, foundation_camera(*g));
  EXPECT_NEAR(r.stats.get_count("edges_in_L"), 418, 8);
  // 453 while the probes looked at one point per pixel of their length; walking every pixel
  // they cross, fewer runs break where a line at 45° or a line's end slipped between points.
  EXPECT_NEAR(r.stats.get_count("segments"), 421, 10);
}
