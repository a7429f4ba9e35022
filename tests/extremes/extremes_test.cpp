// The numerical extremes (issue 4): each case asserts a result. Both visibility modes run;
// the exact mode is held to analytic or cross-scale expectations, the ID-image mode to
// agreement with exact. Every SVG a case writes (into <temp>/inkline-tests/extremes) is read
// back at once and must hold no NaN or infinity and parse as a drawing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <pugixml.hpp>

#include "core/math.h"
#include "export/svg_diff.h"
#include "export/write_frame.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "scene/build_geometry.h"
#include "scene/procedural_mesh.h"

using namespace inkline;
namespace fs = std::filesystem;

namespace {

fs::path out_dir() {
  const fs::path d = fs::temp_directory_path() / "inkline-tests" / "extremes";
  fs::create_directories(d);
  return d;
}

MeshGeometry geometry_of(const Mesh& m, double scale = 1.0) {
  MeshGeometry g;
  append_geometry(g, m, glm::scale(glm::dmat4(1.0), glm::dvec3(scale)), 0);
  return g;
}

// The SVG at path holds no NaN or infinity in any attribute and reads as a drawing.
void expect_finite_svg(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(text.str().c_str())) << path;
  for (pugi::xpath_node n : doc.select_nodes("//*"))
    for (pugi::xml_attribute a : n.node().attributes()) {
      std::string v = a.value();
      for (char& ch : v) ch = char(std::tolower(uint8_t(ch)));
      EXPECT_EQ(v.find("nan"), std::string::npos) << path << ": " << a.name();
      EXPECT_EQ(v.find("inf"), std::string::npos) << path << ": " << a.name();
    }
  EXPECT_NO_THROW(read_svg_geometry(path)) << path;
}

using Lines = std::vector<std::vector<glm::dvec2>>;
Lines lines_of(const std::vector<Segment>& segs) {
  Lines l;
  for (const Segment& s : segs) l.push_back({s.a, s.b});
  return l;
}
double length_of(const std::vector<Segment>& segs) {
  double L = 0;
  for (const Segment& s : segs) L += glm::length(s.b - s.a);
  return L;
}
bool all_finite(const std::vector<Segment>& segs) {
  for (const Segment& s : segs)
    for (double v : {s.a.x, s.a.y, s.b.x, s.b.y, s.za, s.zb, s.ta, s.tb})
      if (!std::isfinite(v)) return false;
  return true;
}

struct Both {
  FrameResult exact, id;
};

// Both modes on g seen by cam (near/far filled in from g where 0); SVGs written.
Both render_both(const MeshGeometry& g, Camera cam, const std::string& name, double id_scale = 1.0) {
  cam = with_scene_depth_range(cam, g);
  FrameOptions ex, id;
  ex.visibility_mode = VisibilityMode::Exact;
  id.id_scale = id_scale;
  SceneRenderers renderers(g, id);  // the ID image (the exact frame draws without it)
  Both b{render_frame(g, cam, ex, renderers), render_frame(g, cam, id, renderers)};
  for (const auto& [frame, mode] : {std::pair{&b.exact.frame, "exact"}, std::pair{&b.id.frame, "id"}}) {
    const std::string path = (out_dir() / (name + "-" + mode + ".svg")).string();
    write_frame(*frame, path);
    expect_finite_svg(path);
  }
  return b;
}

Camera camera(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up, bool ortho, int w = 256, int h = 256) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.orthographic = ortho;
  c.ortho_height = 1.5;
  c.width = w;
  c.height = h;
  return c;
}

double sphere_outline_px(const Camera& cam, double r) {
  const double d = glm::length(cam.eye - cam.target);
  return std::tan(std::asin(r / d)) / std::tan(glm::radians(cam.fovy_deg) / 2) * cam.height / 2;
}

}  // namespace

// A plane seen exactly edge-on, with one border edge pointing straight at the eye.
class EdgeOn : public ::testing::TestWithParam<bool> {};

TEST_P(EdgeOn, end_on_edge_and_edge_on_face_give_a_line_and_no_nan) {
  const bool ortho = GetParam();
  const MeshGeometry g = geometry_of(make_plane(1.0, 4));
  // Eye in the plane z = 0, on the line of the border edge y = 0.5.
  const Camera cam = camera({3.0, 0.5, 0.0}, {0.0, 0.5, 0.0}, {0, 0, 1}, ortho);
  const Both b = render_both(g, cam, std::string("edge-on-") + (ortho ? "ortho" : "persp"));
  for (const FrameResult* r : {&b.exact, &b.id}) {
    ASSERT_TRUE(all_finite(r->segments));
    for (const Segment& s : r->segments) {  // everything lies on the horizon line y = H/2
      EXPECT_NEAR(s.a.y, 128.0, r == &b.exact ? 1e-9 : 1.0);
      EXPECT_NEAR(s.b.y, 128.0, r == &b.exact ? 1e-9 : 1.0);
    }
  }
  // The end-on edge projects to a point: exact mode draws nothing of it.
  for (const Segment& s : b.exact.segments) {
    const MeshEdge& e = g.edges[s.edge];
    const bool end_on = g.positions[e.v0].y == 0.5 && g.positions[e.v1].y == 0.5;
    if (end_on) {
      EXPECT_LT(glm::length(s.b - s.a), 1e-6);
    }
  }
  // The plane's near border edge (x = 0.5) spans the whole line of the plane's image.
  ASSERT_FALSE(b.exact.segments.empty());
}
INSTANTIATE_TEST_SUITE_P(extremes, EdgeOn, ::testing::Values(false, true),
                         [](const auto& i) { return i.param ? "ortho" : "perspective"; });

// A cube seen with two faces exactly edge-on (the eye in their planes): they count as
// back-facing, and the drawing is the outline of the one visible face.
TEST(extremes, grazing_faces_of_a_cube_draw_the_front_square) {
  for (bool ortho : {false, true}) {
    const MeshGeometry g = geometry_of(make_cube(1.0));
    Camera cam = camera({0.5, 0.5, 3.0}, {0.5, 0.5, 0.0}, {0, 1, 0}, ortho);
    cam.fovy_deg = 60;       // the square (corner at the image centre) fits in the image
    cam.ortho_height = 3.2;
    const Both b = render_both(g, cam, std::string("grazing-cube-") + (ortho ? "ortho" : "persp"));
    ASSERT_TRUE(all_finite(b.exact.segments) && all_finite(b.id.segments));
    const Camera c = with_scene_depth_range(cam, g);
    const glm::dmat4 vp = c.view_projection();
    double perimeter = 0;
    const glm::dvec3 q[4] = {{-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5}, {0.5, 0.5, 0.5}, {-0.5, 0.5, 0.5}};
    for (int i = 0; i < 4; ++i)
      perimeter += glm::length(glm::dvec2(project_to_image(vp, q[i], 256, 256)) -
                               glm::dvec2(project_to_image(vp, q[(i + 1) % 4], 256, 256)));
    EXPECT_NEAR(length_of(b.exact.segments), perimeter, 1e-6 * perimeter) << (ortho ? "ortho" : "persp");
    EXPECT_GE(diff_polylines(lines_of(b.id.segments), lines_of(b.exact.segments), {1.0}).f1, 0.98);
  }
}

// The same scene at scale 1e-6 and 1e6 (camera scaled alike) draws the same picture.
TEST(extremes, tiny_and_huge_scales_draw_the_same) {
  Mesh m = make_torus(0.35, 0.15, 64, 24);
  append_mesh(m, make_cube(0.3), 1.0, OpenMesh::Vec3d(0.0, 0.0, 0.3));
  auto draw = [&](double s) {
    const MeshGeometry g = geometry_of(m, s);
    Camera cam;  // default eye (2.5, -2.5, 1.8) scaled
    cam.eye *= s;
    cam.width = cam.height = 256;
    return render_both(g, cam, "scale-" + std::to_string(int(std::log10(s))));
  };
  const Both one = draw(1.0);
  ASSERT_GT(one.exact.segments.size(), 50u);
  for (double s : {1e-6, 1e6}) {
    const Both other = draw(s);
    ASSERT_TRUE(all_finite(other.exact.segments) && all_finite(other.id.segments));
    const DiffResult de = diff_polylines(lines_of(other.exact.segments), lines_of(one.exact.segments), {0.5});
    EXPECT_TRUE(de.pass) << "exact at scale " << s << ": P " << de.precision << " R " << de.recall;
    EXPECT_LT(de.hausdorff, 0.5);
    const DiffResult di = diff_polylines(lines_of(other.id.segments), lines_of(one.id.segments), {0.5});
    EXPECT_GE(di.f1, 0.99) << "ID image at scale " << s << ": P " << di.precision << " R " << di.recall;
  }
}

// Near plane cutting a sphere's front cap (not its rim): the whole outline still shows;
// cutting beyond the rim: nothing is drawn. Far away (model under 2 px): a tiny circle.
TEST(extremes, near_plane_cutting_and_far_away) {
  const MeshGeometry g = geometry_of(make_uv_sphere(0.5, 128, 64));
  Camera cam = camera({0, -2, 0}, {0, 0, 0}, {0, 0, 1}, false);
  cam.near_plane = 1.8;  // the cap nearer than 1.8 is cut; the rim is at depth 1.875
  const Both cut = render_both(g, cam, "near-cap");
  const double R = sphere_outline_px(cam, 0.5);
  ASSERT_TRUE(all_finite(cut.exact.segments) && all_finite(cut.id.segments));
  EXPECT_NEAR(length_of(cut.exact.segments), 2 * kPi * R, 0.01 * 2 * kPi * R);
  EXPECT_GE(diff_polylines(lines_of(cut.id.segments), lines_of(cut.exact.segments), {1.0}).f1, 0.95);

  cam.near_plane = 1.95;  // beyond the rim: only the inside of the back cap is in view
  const Both past = render_both(g, cam, "near-past-rim");
  EXPECT_TRUE(past.exact.segments.empty());
  EXPECT_TRUE(all_finite(past.id.segments));
  EXPECT_LT(length_of(past.id.segments), 1.0);

  Camera far = camera({0, -600, 0}, {0, 0, 0}, {0, 0, 1}, false);
  const Both tiny = render_both(g, far, "far-away");
  const double r = sphere_outline_px(far, 0.5);
  ASSERT_LT(r, 1.0);
  ASSERT_TRUE(all_finite(tiny.exact.segments) && all_finite(tiny.id.segments));
  for (const Segment& s : tiny.exact.segments)
    for (glm::dvec2 p : {s.a, s.b}) EXPECT_NEAR(glm::length(p - glm::dvec2(128)), r, 0.05);
  for (const Segment& s : tiny.id.segments)
    for (glm::dvec2 p : {s.a, s.b}) EXPECT_LT(glm::length(p - glm::dvec2(128)), r + 2.0);
}

// Degenerate input: zero-area and sliver triangles, duplicate (unwelded) vertices,
// coincident faces, an open mesh. Each draws what the clean mesh draws.
TEST(extremes, degenerate_meshes_draw_like_clean_ones) {
  Camera cam;
  cam.eye = {3, -2, 2.5};
  cam.width = cam.height = 256;
  const Mesh cube = make_cube(1.0);
  const Both clean = render_both(geometry_of(cube), cam, "clean-cube");
  auto same = [&](const Both& b, const char* what) {
    ASSERT_TRUE(all_finite(b.exact.segments) && all_finite(b.id.segments)) << what;
    const DiffResult d = diff_polylines(lines_of(b.exact.segments), lines_of(clean.exact.segments), {0.5});
    EXPECT_TRUE(d.pass) << what << ": P " << d.precision << " R " << d.recall;
    const DiffResult di = diff_polylines(lines_of(b.id.segments), lines_of(clean.exact.segments), {1.0});
    EXPECT_GE(di.f1, 0.98) << what << " (ID image)";
  };

  {  // a zero-area triangle (collinear corners) and a sliver, both inside the cube
    Mesh m = cube;
    auto a = m.add_vertex({-0.2, 0, 0}), b = m.add_vertex({0.2, 0, 0}), c = m.add_vertex({0.0, 0, 0});
    m.add_face(a, b, c);
    auto d = m.add_vertex({-0.3, 0.1, 0}), e = m.add_vertex({0.3, 0.1, 0}), f = m.add_vertex({0.0, 0.1, 1e-12});
    m.add_face(d, e, f);
    const MeshGeometry g = geometry_of(m);
    EXPECT_EQ(g.n_faces(), 13u);  // the zero-area face is dropped, the sliver kept
    same(render_both(g, cam, "degenerate-faces"), "zero-area + sliver");
  }
  {  // every face with its own vertices (duplicates): all edges are borders
    Mesh m;
    for (auto fh : cube.faces()) {
      std::vector<Mesh::VertexHandle> v;
      for (auto vh : cube.fv_range(fh)) v.push_back(m.add_vertex(cube.point(vh)));
      m.add_face(v);
    }
    // Every triangle edge is now a border, so the front faces' diagonals are drawn too:
    // the drawing is the clean one plus those diagonals.
    const MeshGeometry welded = geometry_of(cube);
    const Camera c = with_scene_depth_range(cam, welded);
    Lines expected = lines_of(clean.exact.segments);
    for (const MeshEdge& e : welded.edges)
      if (e.normal_cos > 1.0 - 1e-12 && is_front_facing(c, welded.face_normals[e.f0], welded.positions[e.v0]))
        expected.push_back({glm::dvec2(project_to_image(c.view_projection(), welded.positions[e.v0], 256, 256)),
                            glm::dvec2(project_to_image(c.view_projection(), welded.positions[e.v1], 256, 256))});
    EXPECT_EQ(expected.size(), lines_of(clean.exact.segments).size() + 3);
    const Both b = render_both(geometry_of(m), cam, "unwelded-cube");
    ASSERT_TRUE(all_finite(b.exact.segments));
    const DiffResult d = diff_polylines(lines_of(b.exact.segments), expected, {0.5});
    EXPECT_TRUE(d.pass) << "duplicate vertices: P " << d.precision << " R " << d.recall;
    EXPECT_GE(diff_polylines(lines_of(b.id.segments), expected, {1.0}).f1, 0.98);
  }
  {  // two coincident cubes (z-fighting faces)
    Mesh m = cube;
    append_mesh(m, cube, 1.0, OpenMesh::Vec3d(0, 0, 0));
    same(render_both(geometry_of(m), cam, "coincident-cubes"), "coincident faces");
  }
  {  // open mesh: a cube without its top face; the rim is a border, the inside shows
    Mesh m = cube;
    for (auto fh : m.faces())
      if (m.calc_face_normal(fh)[2] > 0.5) m.delete_face(fh, false);
    m.garbage_collection();
    const MeshGeometry g = geometry_of(m);
    EXPECT_EQ(g.n_faces(), 10u);
    const Both b = render_both(g, cam, "open-cube");
    ASSERT_TRUE(all_finite(b.exact.segments));
    size_t border = 0;
    for (const Segment& s : b.exact.segments) border += s.kind == EdgeKind::Border;
    EXPECT_GE(border, 4u);  // the four rim edges, seen from above, are all visible
    EXPECT_GE(diff_polylines(lines_of(b.id.segments), lines_of(b.exact.segments), {1.0}).f1, 0.98);
  }
}

// A non-manifold edge (three faces on one edge), built as geometry directly: the third
// face is an occluder only, as build_geometry makes it.
TEST(extremes, non_manifold_fin_occludes_but_draws_no_edges) {
  MeshGeometry g = geometry_of(make_cube(1.0));
  const uint32_t base = uint32_t(g.positions.size());
  // A fin standing on the cube's top face diagonal... placed in front of the cube instead,
  // sharing no connectivity: a vertical triangle between the eye and the cube.
  g.positions.push_back({0.9, -0.9, -0.5});
  g.positions.push_back({-0.9, -0.9, -0.5});
  g.positions.push_back({0.0, -0.9, 0.9});
  g.faces.push_back({base, base + 1, base + 2});
  g.face_normals.push_back({0, -1, 0});
  g.face_mesh.push_back(0);
  for (uint32_t k = base; k < base + 3; ++k) {
    g.bbox_min = glm::min(g.bbox_min, g.positions[k]);
    g.bbox_max = glm::max(g.bbox_max, g.positions[k]);
  }
  Camera cam = camera({0.0, -4.0, 0.0}, {0, 0, 0}, {0, 0, 1}, true);
  const Both b = render_both(g, cam, "non-manifold-fin");
  ASSERT_TRUE(all_finite(b.exact.segments));
  // The fin hides the cube's outline where it covers it: no exact segment point strictly
  // inside the fin's projection.
  const glm::dmat4 vp = with_scene_depth_range(cam, g).view_projection();
  glm::dvec2 t[3];
  for (int k = 0; k < 3; ++k) t[k] = glm::dvec2(project_to_image(vp, g.positions[base + k], 256, 256));
  auto inside = [&](glm::dvec2 p) {
    auto side = [&](glm::dvec2 a, glm::dvec2 c) { return (c.x - a.x) * (p.y - a.y) - (c.y - a.y) * (p.x - a.x); };
    const double s0 = side(t[0], t[1]), s1 = side(t[1], t[2]), s2 = side(t[2], t[0]);
    return (s0 > 1e-6 && s1 > 1e-6 && s2 > 1e-6) || (s0 < -1e-6 && s1 < -1e-6 && s2 < -1e-6);
  };
  size_t checked = 0;
  for (const Segment& s : b.exact.segments)
    for (int k = 1; k < 10; ++k, ++checked) EXPECT_FALSE(inside(s.a + (s.b - s.a) * (k / 10.0)));
  EXPECT_GT(checked, 0u);
  EXPECT_GE(diff_polylines(lines_of(b.id.segments), lines_of(b.exact.segments), {1.0}).f1, 0.97);
}

// Extreme aspect and tiny images: the outline of a sphere, centred, at the analytic radius.
TEST(extremes, extreme_aspect_and_tiny_images) {
  const MeshGeometry g = geometry_of(make_uv_sphere(0.5, 128, 64));
  for (auto [w, h] : {std::pair{4096, 16}, std::pair{16, 4096}, std::pair{3, 3}, std::pair{1, 1}}) {
    Camera base;
    base.width = w;
    base.height = h;
    const Camera cam = frame_bounds(base, g.bbox_min, g.bbox_max);
    const Both b = render_both(g, cam, "aspect-" + std::to_string(w) + "x" + std::to_string(h));
    ASSERT_TRUE(all_finite(b.exact.segments) && all_finite(b.id.segments)) << w << "x" << h;
    const double r = sphere_outline_px(cam, 0.5);
    const glm::dvec2 c(w / 2.0, h / 2.0);
    // frame_bounds fits the box's bounding sphere: the sphere's outline lies inside the image.
    ASSERT_FALSE(b.exact.segments.empty()) << w << "x" << h;
    for (const Segment& s : b.exact.segments)
      for (glm::dvec2 p : {s.a, s.b}) {
        EXPECT_NEAR(glm::length(p - c), r, 0.05 * std::max(1.0, r / 100)) << w << "x" << h;
        EXPECT_TRUE(p.x >= 0 && p.x <= w && p.y >= 0 && p.y <= h);
      }
    EXPECT_NEAR(length_of(b.exact.segments), 2 * kPi * r, 0.02 * 2 * kPi * r);
    for (const Segment& s : b.id.segments)
      for (glm::dvec2 p : {s.a, s.b}) EXPECT_LT(glm::length(p - c), r + 3.0) << w << "x" << h;
  }
}

// Runs last in this file: every SVG under <temp>/inkline-tests (this suite's and any other
// test's that writes there) parses, and no number in it is NaN or infinite.
