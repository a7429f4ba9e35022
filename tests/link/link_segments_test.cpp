#include "link/link_segments.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "export/svg_diff.h"
#include "geom/predicates.h"
#include "link/path_stats.h"
#include "raster/id_image.h"
#include "scene/procedural_mesh.h"
#include "link/link_checks.h"
#include "support/scenes.h"

using namespace inkline;
using namespace inkline::test;

namespace {

Segment seg(glm::dvec2 a, glm::dvec2 b, uint32_t edge) { return segment(a, b, edge); }


// Geometry with n edges in mesh 0 (link_segments reads only edge_mesh).
MeshGeometry edges_only(size_t n) {
  MeshGeometry g;
  g.edges.resize(n);
  g.edge_mesh.assign(n, 0);
  return g;
}

}  // namespace

// Four sides of a square, given in scrambled order and directions, close into one loop.
TEST(link_segments, square_of_segments_is_one_closed_path) {
  const std::vector<Segment> segs = {seg({10, 10}, {20, 10}, 0), seg({20, 20}, {20, 10}, 1),
                                     seg({10, 20}, {10, 10}, 3), seg({20, 20}, {10, 20}, 2)};
  LinkOptions opt;
  opt.max_angle_deg = 91;  // the corners turn by 90°
  const auto paths = link_segments(segs, edges_only(4), nullptr, {}, opt);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_TRUE(paths[0].closed);
  EXPECT_EQ(paths[0].points.size(), 4u);
  EXPECT_DOUBLE_EQ(path_length(paths[0]), 40.0);
  // With the paper's θmax = 45° the corners are not linked.
  EXPECT_EQ(link_segments(segs, edges_only(4), nullptr, {}).size(), 4u);
}

// CHECK-MATCH: gap above Dmax, angle at θmax, and ends overlapping by more than
// tol::kLinkOverlapPx are rejected; ends overlapping by less meet at their midpoint.
TEST(link_segments, check_match_rejections) {
  const MeshGeometry g = edges_only(2);
  EXPECT_EQ(link_segments({seg({0, 0}, {10, 0}, 0), seg({11.9, 0}, {20, 0}, 1)}, g, nullptr, {}).size(), 1u);
  EXPECT_EQ(link_segments({seg({0, 0}, {10, 0}, 0), seg({12.1, 0}, {20, 0}, 1)}, g, nullptr, {}).size(), 2u);
  // Just over θmax is rejected, 44° is linked.
  const double r45 = 45.01 * kPi / 180.0, r44 = 44.0 * kPi / 180.0;
  EXPECT_EQ(link_segments({seg({0, 0}, {10, 0}, 0), seg({10, 0}, {10 + 10 * std::cos(r45), 10 * std::sin(r45)}, 1)}, g, nullptr, {}).size(), 2u);
  EXPECT_EQ(link_segments({seg({0, 0}, {10, 0}, 0), seg({10, 0}, {10 + 10 * std::cos(r44), 10 * std::sin(r44)}, 1)}, g, nullptr, {}).size(), 1u);
  // Within 1e-7° of θmax either way: the shortcut that drops far turns before atan2 leaves
  // the decision to the angle itself.
  const double below = (45.0 - 1e-7) * kPi / 180.0, above = (45.0 + 1e-7) * kPi / 180.0;
  EXPECT_EQ(link_segments({seg({0, 0}, {10, 0}, 0), seg({10, 0}, {10 + 10 * std::cos(below), 10 * std::sin(below)}, 1)}, g, nullptr, {}).size(), 1u);
  EXPECT_EQ(link_segments({seg({0, 0}, {10, 0}, 0), seg({10, 0}, {10 + 10 * std::cos(above), 10 * std::sin(above)}, 1)}, g, nullptr, {}).size(), 2u);
  // n starts 0.7 px behind s's end: the ends overlap too much.
  EXPECT_EQ(link_segments({seg({0, 0}, {10, 0}, 0), seg({9.3, 0.5}, {20, 1}, 1)}, g, nullptr, {}).size(), 2u);
  // 0.4 px behind: linked, both ends moved to their midpoint (9.8, 0.25), no step back.
  const auto met = link_segments({seg({0, 0}, {10, 0}, 0), seg({9.6, 0.5}, {20, 1}, 1)}, g, nullptr, {});
  ASSERT_EQ(met.size(), 1u);
  ASSERT_EQ(met[0].points.size(), 3u);
  EXPECT_NEAR(met[0].points[1].x, 9.8, 1e-12);
  EXPECT_NEAR(met[0].points[1].y, 0.25, 1e-12);
  EXPECT_EQ(count_zigzags(met[0]), 0u);
}

// A better-aligned candidate replaces a link; the divorced segment links elsewhere on its
// second chance.
TEST(link_segments, better_angle_wins_and_divorced_relink) {
  // s0 ends at (10,0). s1 leaves at 30°, s2 straight on (both start at (10,0)); s1 is tried
  // first and linked, then s2 (0°) replaces it.
  const double r = 30.0 * kPi / 180.0;
  const std::vector<Segment> segs = {seg({0, 0}, {10, 0}, 0),
                                     seg({10, 0}, {10 + 10 * std::cos(r), 10 * std::sin(r)}, 1),
                                     seg({10, 0}, {20, 0}, 2)};
  const auto paths = link_segments(segs, edges_only(3), nullptr, {});
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].points.size(), 3u);  // s0 + s2, straight
  EXPECT_DOUBLE_EQ(path_length(paths[0]), 20.0);
}

// Three visible runs of one edge (a hidden sample between each): the middle one lies in
// the gap between the other two, which are within Dmax of each other. The tie on θ (0: one
// edge) goes to the nearer end, so the chain is one path through all three; linking the
// outer two directly would leave the middle one a path of its own.
TEST(link_segments, runs_of_one_edge_link_in_order) {
  const glm::dvec2 d = glm::normalize(glm::dvec2(1.0, 0.37));  // not axis-aligned: rounding
  auto at = [&](double x) { return glm::dvec2(3, 5) + d * x; };
  std::vector<Segment> segs = {seg(at(0), at(10), 7), seg(at(11.5), at(20), 7), seg(at(10.5), at(11), 7)};
  const auto paths = link_segments(segs, edges_only(8), nullptr, {});
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].points.size(), 6u);
}

// Departure from Figure 5 (docs/pipeline.md, "Linking"): two segments whose edges share a
// mesh vertex, each stopping short of it (here 1.2 px each, gap 2.36 px > Dmax), meet at the
// vertex when the shortfalls are within tol::kLinkVertexSlackPx ID px; the path goes
// through the vertex. With a shortfall beyond the slack they stay apart.
TEST(link_segments, ends_short_of_a_shared_vertex_meet_there) {
  MeshGeometry g;
  g.edges = {MeshEdge{0, 1}, MeshEdge{1, 2}, MeshEdge{3, 4}};
  g.edge_mesh = {0, 0, 0};
  IdImage img;
  img.width = img.height = 64;
  img.n_faces = 1;
  img.ids.resize(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) img.ids[size_t(y * 64 + x)] = 2 + uint32_t((x + y) % 3);  // features 0, 1, 2
  const std::vector<FeatureEdge> features = {{0, EdgeKind::Silhouette}, {1, EdgeKind::Silhouette},
                                             {2, EdgeKind::Silhouette}};
  // Edge 0 runs (10,30) -> (30,30) (vertex 1 at x = 30); visible up to x = 28.8 (t = 0.94).
  Segment s = seg({10, 30}, {28.8, 30}, 0);
  s.ta = 0.0, s.tb = 0.94;
  // Edge 1 leaves vertex 1 at 20°, 10 px long, and is visible from 1.2 px on (t = 0.12).
  const glm::dvec2 dir(std::cos(20.0 * kPi / 180.0), std::sin(20.0 * kPi / 180.0));
  Segment n = seg(glm::dvec2(30, 30) + 1.2 * dir, glm::dvec2(30, 30) + 10.0 * dir, 1);
  n.ta = 0.12, n.tb = 1.0;
  ASSERT_GT(glm::length(n.a - s.b), 2.0);
  auto paths = link_segments({s, n}, g, &img, features);
  ASSERT_EQ(paths.size(), 1u);
  ASSERT_EQ(paths[0].points.size(), 5u);
  EXPECT_NEAR(paths[0].points[2].x, 30.0, 1e-9);  // through the vertex, then on along n
  EXPECT_NEAR(paths[0].points[2].y, 30.0, 1e-9);
  EXPECT_EQ(count_zigzags(paths[0]), 0u);
  // Edge 2 (elsewhere in the mesh) starting 2.5 px from s's edge end, its own end 3 px
  // behind it: s may reach its end, but the gap from there is beyond Dmax.
  Segment far = seg(glm::dvec2(30, 30) + 2.5 * dir, glm::dvec2(30, 30) + 10.0 * dir, 2);
  far.ta = 0.3;
  EXPECT_EQ(link_segments({s, far}, g, &img, features).size(), 2u);
  // A shortfall beyond the slack (edge 0 visible only to x = 27.9, t = 0.895): no link.
  n.edge = 1, n.ta = 0.12;
  s.b = {27.9, 30}, s.tb = 0.895;
  EXPECT_EQ(link_segments({s, n}, g, &img, features).size(), 2u);
}

// Departure (docs/pipeline.md, "Linking"): the piece joining two ends is held to θmax when
// longer than tol::kLinkBridgeFreePx. Two parallel runs 1.5 px apart side by side, end to
// end 1.8 px apart, would link into a staircase: they do not; 0.6 px apart they do.
TEST(link_segments, joining_piece_turns_less_than_theta_max) {
  const MeshGeometry g = edges_only(2);
  for (double offset : {0.6, 1.5}) {
    SCOPED_TRACE(offset);
    const double along = std::sqrt(1.8 * 1.8 - offset * offset);
    const std::vector<Segment> segs = {seg({0, 0}, {10, 0}, 0), seg({10 + along, offset}, {20, offset}, 1)};
    EXPECT_EQ(link_segments(segs, g, nullptr, {}).size(), offset < 1.0 ? 1u : 2u);
  }
}

const std::vector<glm::dvec3> kSphereViews = {{0, -3, 0},     {2, -1.5, 1.2}, {0.3, 0.2, 2.5},
                                              {-1.1, 2.2, -1.4}, {0.2, -3, 0.1}, {1.7, 2.1, 0.6}};
const double kIdScales[] = {1.0, 2.0, 4.0};

// Largest distance from the paths' points (every 0.25 px) to the sphere's analytic outline:
// the circle (the sphere is centred on the optical axis) of radius
// tan(asin(r / d)) / tan(fovy / 2) · H / 2 around the image centre.
double distance_to_sphere_outline(const std::vector<Path>& paths, const Camera& cam, double r) {
  const double d = glm::length(cam.eye - cam.target);
  const double R = std::tan(std::asin(r / d)) / std::tan(cam.fovy_deg * kPi / 360.0) * cam.height / 2.0;
  const glm::dvec2 c(cam.width / 2.0, cam.height / 2.0);
  double worst = 0.0;
  for (const Path& p : paths)
    for (auto [a, b] : pieces(p))
      for (glm::dvec2 q : sample_segment(a, b, 0.25)) worst = std::max(worst, std::fabs(glm::length(q - c) - R));
  return worst;
}

// A sphere's outline at several views and ID-image scales: one closed path (the issue's
// check), no zig-zag, on the analytic outline within 1 px, covering the visible segments
// within 1 px and the reverse (measured: at most 0.97 px, at id-scale 1, where the path
// follows an edge through a vertex its visible run stops short of).
TEST(link_segments, sphere_outline_is_one_closed_path) {
  const MeshGeometry g = geometry_of({{make_uv_sphere(0.5, 128, 64)}});
  for (double scale : kIdScales)
    for (glm::dvec3 eye : kSphereViews) {
      FrameOptions opt;
      opt.id_scale = scale;
      const Camera cam = look_at(g, eye);
      const FrameResult r = render(g, cam, opt);
      SCOPED_TRACE("id-scale " + std::to_string(scale) + " eye " + std::to_string(eye.x) + "," +
                   std::to_string(eye.y) + "," + std::to_string(eye.z));
      ASSERT_EQ(r.paths.size(), 1u);
      EXPECT_TRUE(r.paths[0].closed);
      EXPECT_EQ(r.stats.get_count("zigzags"), 0.0);
      EXPECT_LE(distance_to_sphere_outline(r.paths, cam, 0.5), 1.0);
      EXPECT_LE(max_distance(r.segments, r.paths), 1.0);
      EXPECT_LE(max_distance(r.paths, r.segments), 1.0);
    }
}

// Outer loop of a torus seen at 30° above its plane (the longest path) is closed, at each
// ID-image scale; with it come the visible inner arcs, and no two paths overlap (exactly
// collinearly, or nearly parallel within 1 px) over more than 1 px. Measured paths
// (id-scale 1, 2, 4): 3, 7, 3 (before parasites were absorbed: 11, 7, 13).
TEST(link_segments, torus_at_30_degrees_outer_loop_closed_no_duplicates) {
  const MeshGeometry g = geometry_of({{make_torus(0.35, 0.15, 128, 48)}});
  FrameOptions exact_opt;
  exact_opt.visibility_mode = VisibilityMode::Exact;
  const double d = 3.0, el = 30.0 * kPi / 180.0;
  for (double scale : kIdScales) {
    SCOPED_TRACE("id-scale " + std::to_string(scale));
    FrameOptions opt;
    opt.id_scale = scale;
    const Camera cam = look_at(g, {0, -d * std::cos(el), d * std::sin(el)});
    const FrameResult r = render(g, cam, opt);
    ASSERT_GE(r.paths.size(), 2u);
    EXPECT_LE(r.paths.size(), 7u);
    size_t outer = 0, closed = 0;
    for (size_t i = 0; i < r.paths.size(); ++i) {
      closed += r.paths[i].closed;
      if (path_length(r.paths[i]) > path_length(r.paths[outer])) outer = i;
    }
    EXPECT_TRUE(r.paths[outer].closed);
    EXPECT_EQ(closed, 1u);  // the inner outline is partly hidden: open arcs
    EXPECT_GE(path_length(r.paths[outer]), 0.5 * r.stats.get_count("path_length_px.max"));
    EXPECT_EQ(longest_overlap(r.paths, /*exact=*/true), 0.0);
    // Nearly parallel within 1 px (the stricter, inexact check): measured 0.65 px at
    // id-scale 2 (two inner arcs side by side where the inner outline dips behind the tube).
    // At id-scale 4 the image resolves them, 1.97 px side by side as in the exact drawing.
    if (scale <= 2) {
      EXPECT_LE(longest_overlap(r.paths, /*exact=*/false), 1.0);
    }
    // What is drawn is the torus's outline: measured F1 0.9971 / 0.9999 / 1.0000.
    const std::vector<Path> exact = render(g, cam, exact_opt).paths;
    EXPECT_GE(diff_polylines(path_polylines(r.paths), path_polylines(exact), {0.25}).f1, 0.995);
    EXPECT_LE(max_distance(r.segments, r.paths), 1.0);
    EXPECT_LE(max_distance(r.paths, r.segments), 1.0);
    EXPECT_EQ(r.stats.get_count("zigzags"), 0.0);
  }
}
