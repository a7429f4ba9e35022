// Every preset on the sphere and the triceratops, through render_frame and the SVG writer:
// outline presets write only filled paths, centerline presets only stroked ones; centerline
// output stays within wiggle amplitude + 0.5 px of the plain output; --clean-outlines makes
// every outline polygon simple.
#include <cmath>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "export/write_frame.h"
#include "geom/predicates.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "scene/build_geometry.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;

namespace {

struct TestScene {
  MeshGeometry g;
  Camera cam;
};

std::unique_ptr<TestScene> sphere_scene() {
  auto s = std::make_unique<TestScene>();
  append_geometry(s->g, make_uv_sphere(0.5, 64, 32), glm::dmat4(1.0), 0);
  s->cam = with_scene_depth_range(frame_bounds(Camera{}, s->g.bbox_min, s->g.bbox_max), s->g);
  return s;
}

std::unique_ptr<TestScene> triceratops_scene() {
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(file)) return nullptr;
  Scene sc;
  sc.source = file;
  sc.meshes.push_back(fitted_mesh(file));
  sc.camera_given = true;  // the default camera of the issue commands, 512²
  PreparedScene p = prepare_scene(sc);
  auto s = std::make_unique<TestScene>();
  s->g = std::move(p.geometry);
  s->cam = p.camera;
  return s;
}

struct SvgPaths {
  int filled = 0, stroked = 0, other = 0;
};

void count_paths(const pugi::xml_node& n, SvgPaths& c) {
  for (const pugi::xml_node child : n.children()) {
    if (std::string(child.name()) == "path") {
      const std::string style = child.attribute("style").value();
      const std::string fill = child.attribute("fill").value();
      const std::string stroke = child.attribute("stroke").value();
      const bool no_fill = style.find("fill:none") != std::string::npos || fill == "none";
      const bool no_stroke = style.find("stroke:none") != std::string::npos || stroke == "none";
      if (no_fill && !no_stroke) ++c.stroked;
      else if (no_stroke && !no_fill) ++c.filled;
      else ++c.other;
    }
    if (std::string(child.name()) != "defs") count_paths(child, c);  // glyphs etc. in <defs>
  }
}

SvgPaths svg_paths(const Frame& frame, const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() / ("inkline-style-" + name + ".svg")).string();
  write_frame(frame, path);
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(path.c_str())) << path;
  SvgPaths c;
  count_paths(doc, c);
  return c;
}

// Points along a stroke: its polyline vertices, or its Bézier chain sampled; a closed
// stroke ends where it started (its closing piece is part of it).
std::vector<glm::dvec2> samples(const Stroke& s) {
  std::vector<glm::dvec2> out;
  if (!s.cubic) {
    out = s.points;
  } else {
    out.push_back(s.points[0]);
    for (size_t i = 0; i + 3 < s.points.size(); i += 3)
      for (int k = 1; k <= 8; ++k) {
        const double t = k / 8.0, u = 1 - t;
        out.push_back(u * u * u * s.points[i] + 3 * u * u * t * s.points[i + 1] +
                      3 * u * t * t * s.points[i + 2] + t * t * t * s.points[i + 3]);
      }
  }
  if (s.closed && out.size() > 2 && out.back() != out.front()) out.push_back(out.front());
  return out;
}

double distance_to_polyline(const std::vector<glm::dvec2>& l, glm::dvec2 q) {
  double best = 1e300;
  for (size_t i = 0; i + 1 < l.size(); ++i) {
    const glm::dvec2 a = l[i], d = l[i + 1] - a;
    const double dd = glm::dot(d, d);
    const double t = dd > 0 ? std::clamp(glm::dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(a + d * t - q));
  }
  if (l.size() == 1) best = glm::length(l[0] - q);
  return best;
}

// The largest distance from any sample of one set of lines to the other set.
double one_way(const std::vector<std::vector<glm::dvec2>>& from, const std::vector<std::vector<glm::dvec2>>& to) {
  double worst = 0.0;
  for (const auto& line : from)
    for (glm::dvec2 q : line) {
      double best = 1e300;
      for (const auto& other : to) best = std::min(best, distance_to_polyline(other, q));
      worst = std::max(worst, best);
    }
  return worst;
}

std::vector<std::vector<glm::dvec2>> sampled(const std::vector<Stroke>& strokes) {
  std::vector<std::vector<glm::dvec2>> out;
  for (const Stroke& s : strokes) out.push_back(samples(s));
  return out;
}

// The largest distance from any sample of one set of lines to the other set (both ways),
// the vector-diff check computed on the stroke geometry.
double hausdorff(const std::vector<Stroke>& a, const std::vector<Stroke>& b) {
  const auto la = sampled(a), lb = sampled(b);
  return std::max(one_way(la, lb), one_way(lb, la));
}

void check_presets(const TestScene& s, const std::string& scene_name) {
  SceneRenderers renderers(s.g, FrameOptions{});
  const FrameResult plain = render_frame(s.g, s.cam, FrameOptions{}, renderers);
  ASSERT_FALSE(plain.frame.strokes(LayerKind::Lines).empty());
  for (const std::string& name : style_preset_names()) {
    SCOPED_TRACE(scene_name + " / " + name);
    FrameOptions opt;
    opt.style.enabled = true;
    opt.style.styles = style_preset(name);
    const FrameResult r = render_frame(s.g, s.cam, opt, renderers);
    EXPECT_GE(r.stats.get_ms("stylize"), 0.0);
    const auto& strokes = r.frame.strokes(LayerKind::Lines);
    ASSERT_FALSE(strokes.empty());
    const SvgPaths c = svg_paths(r.frame, scene_name + "-" + name);
    EXPECT_EQ(c.other, 0);
    if (opt.style.styles.silhouette.mode == StrokeMode::Outline) {
      EXPECT_GT(c.filled, 0);
      EXPECT_EQ(c.stroked, 0);
      // --clean-outlines: every outline polygon simple (CGAL, geom::polygon_is_simple).
      opt.style.clean_outlines = true;
      const FrameResult clean = render_frame(s.g, s.cam, opt, renderers);
      const std::vector<Stroke>& clean_strokes = clean.frame.strokes(LayerKind::Lines);
      int not_simple = 0;
      for (const Stroke& st : clean_strokes)
        not_simple += st.paint == Paint::Fill && !geom::polygon_is_simple(st.points);
      EXPECT_EQ(not_simple, 0) << "of " << clean_strokes.size();
    } else {
      EXPECT_GT(c.stroked, 0);
      EXPECT_EQ(c.filled, 0);
      const double tol = opt.style.styles.silhouette.wiggle_amplitude_px + 0.5;
      const auto& plain_strokes = plain.frame.strokes(LayerKind::Lines);
      EXPECT_LE(hausdorff(strokes, plain_strokes), tol);
      if (const Style& st = opt.style.styles.silhouette; st.dash_period_px > 0.0) {
        // Dashes: each path one stroke with the dash array, its phase the dash offset.
        for (const Stroke& k : strokes) {
          ASSERT_EQ(k.dash.size(), 2u);
          EXPECT_DOUBLE_EQ(k.dash[0], st.dash_on * st.dash_period_px);
          EXPECT_DOUBLE_EQ(k.dash[0] + k.dash[1], st.dash_period_px);
          EXPECT_GE(k.dash_offset, 0.0);
          EXPECT_LT(k.dash_offset, st.dash_period_px);
        }
        const std::string svg = (std::filesystem::temp_directory_path() / ("inkline-style-" + scene_name + "-" + name + ".svg")).string();
        EXPECT_NE(test::slurp(svg).find("stroke-dasharray:8,8"), std::string::npos);
      }
    }
  }
}

}  // namespace

TEST(stylize_presets, sphere_svg_modes_diff_and_clean_outlines) { check_presets(*sphere_scene(), "sphere"); }

TEST(stylize_presets, triceratops_svg_modes_diff_and_clean_outlines) {
  auto s = triceratops_scene();
  if (!s) GTEST_SKIP() << "samples/meshes/triceratops.off missing: run samples/fetch-meshes.sh";
  check_presets(*s, "triceratops");
}
