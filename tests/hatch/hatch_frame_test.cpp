// Hatching of real frames: strokes never cross a visible silhouette or crease (sphere, torus,
// triceratops), ink grows from the lit to the dark side of a sphere, a lit plane gets parallel
// strokes, and the pipeline puts the layer under the lines.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "geom/predicates.h"
#include "hatch/hatch_frame.h"
#include "pipeline/prepare_scene.h"
#include "raster/silhouette_image.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

namespace inkline {
namespace {

FrameResult hatched(const MeshGeometry& g, const Camera& cam, glm::dvec3 light = {-1, 1, 2}) {
  FrameOptions opt;
  opt.hatch.enabled = true;
  opt.light_dir = light;
  return test::render(g, cam, opt);
}

const Layer& layer(const Frame& f, LayerKind kind) {
  const Layer* l = f.find(kind);
  if (!l) throw std::runtime_error("no layer of that kind");
  return *l;
}

// Number of hatch strokes whose flattened curve meets an outline polyline anywhere but at one
// of the hatch stroke's end points.
size_t crossings(const Frame& f) {
  std::vector<std::pair<glm::dvec2, glm::dvec2>> outline;
  for (const Stroke& s : layer(f, LayerKind::Lines).strokes) {
    const auto pl = stroke_polyline(s);
    for (size_t i = 1; i < pl.size(); ++i) outline.push_back({pl[i - 1], pl[i]});
  }
  size_t bad = 0;
  for (const Stroke& h : layer(f, LayerKind::Hatching).strokes) {
    const auto pl = stroke_polyline(h);
    bool hit = false;
    for (size_t i = 1; i < pl.size() && !hit; ++i)
      for (const auto& [c, d] : outline) {
        if (!geom::segments_intersect(pl[i - 1], pl[i], c, d)) continue;
        const bool at_end = (i == 1 && geom::orient2d(c, d, pl[0]) == geom::Orientation::Collinear) ||
                            (i + 1 == pl.size() && geom::orient2d(c, d, pl.back()) == geom::Orientation::Collinear);
        if (!at_end) { hit = true; break; }
      }
    bad += hit;
  }
  return bad;
}

TEST(hatch_frame, sphere_strokes_do_not_cross_the_outline) {
  const MeshGeometry g = test::geometry_of({{make_uv_sphere()}});
  const FrameResult r = hatched(g, test::look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 256, 256));
  ASSERT_GT(layer(r.frame, LayerKind::Hatching).strokes.size(), 50u);
  EXPECT_EQ(crossings(r.frame), 0u);
  ASSERT_EQ(r.frame.layers.size(), 2u);  // drawn under the lines, each layer named
  EXPECT_EQ(r.frame.layers[0].kind, LayerKind::Hatching);
  EXPECT_EQ(r.frame.layers[0].name, "hatching");
  EXPECT_EQ(r.frame.layers[1].kind, LayerKind::Lines);
  EXPECT_EQ(r.frame.layers[1].name, "silhouette");  // a layer per kind of line: the sphere has only its outline
  EXPECT_EQ(r.stats.get_count("hatch_strokes"), double(layer(r.frame, LayerKind::Hatching).strokes.size()));
  EXPECT_GE(r.stats.get_count("tone_error"), 0.0);
  EXPECT_GE(r.stats.get_ms("hatch"), 0.0);
  for (const Stroke& s : layer(r.frame, LayerKind::Hatching).strokes) {
    EXPECT_TRUE(s.cubic);
    EXPECT_EQ((s.points.size() - 1) % 3, 0u);
  }
}

TEST(hatch_frame, torus_strokes_do_not_cross_the_outline) {
  const MeshGeometry g = test::geometry_of({{make_torus()}});
  const FrameResult r = hatched(g, test::look_at(g, {2.0, -2.0, 1.6}, glm::dvec3(0.0), 320, 320));
  ASSERT_GT(layer(r.frame, LayerKind::Hatching).strokes.size(), 50u);
  EXPECT_EQ(crossings(r.frame), 0u);
}

TEST(hatch_frame, triceratops_strokes_do_not_cross_silhouettes_or_creases) {
  auto g = test::sample_geometry("triceratops");
  if (!g) GTEST_SKIP() << "triceratops.off missing: run samples/fetch-meshes.sh";
  Camera cam = frame_bounds(Camera{}, g->bbox_min, g->bbox_max);
  cam.width = 640, cam.height = 480;
  cam = with_scene_depth_range(cam, *g);
  const FrameResult r = hatched(*g, cam);
  ASSERT_GT(layer(r.frame, LayerKind::Hatching).strokes.size(), 300u);
  EXPECT_EQ(crossings(r.frame), 0u);
}

TEST(hatch_frame, sphere_lit_from_one_side_has_more_ink_on_the_dark_side) {
  // Light from screen-right: ink per object pixel grows monotonically from right to left.
  const MeshGeometry g = test::geometry_of({{make_uv_sphere()}});
  const Camera cam = test::look_at(g, {0, -3, 0}, glm::dvec3(0.0), 256, 256, 30.0);
  FrameOptions fo;
  fo.hatch.enabled = true;
  fo.hatch.tone.ambient = 0.15;
  const glm::dvec3 light(1, 0, 0);
  SceneRenderers renderers(g, fo);
  const ToneImage tone = renderers.tone().render(cam, light);
  FrameResult fr = test::render(g, cam);
  const HatchFrame h = hatch_frame(renderers, g, cam, light, fr.frame.strokes(LayerKind::Lines), fo.hatch);
  // The dark half (n·l ≤ 0, tone = ambient) and four vertical bands over the lit half, from
  // the terminator (the disc's centre) to the lit limb.
  int x0 = 256, x1 = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x)
      if (tone.on_object(x, y)) x0 = std::min(x0, x), x1 = std::max(x1, x);
  const double xc = 0.5 * (x0 + x1 + 1);
  const int bands = 5;  // 0 = dark half, 1..4 = lit half
  std::vector<double> ink(bands, 0.0), area(bands, 0.0);
  auto band = [&](double x) {
    return x < xc ? 0 : std::clamp(1 + int((x - xc) / (x1 + 1 - xc) * 4), 1, bands - 1);
  };
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x)
      if (tone.on_object(x, y)) area[size_t(band(x + 0.5))] += 1;
  for (const Stroke& s : h.layer.strokes) {
    const auto pl = stroke_polyline(s);
    for (size_t i = 1; i < pl.size(); ++i)
      ink[size_t(band(0.5 * (pl[i - 1].x + pl[i].x)))] += glm::length(pl[i] - pl[i - 1]);
  }
  for (int k = 1; k < bands; ++k)
    EXPECT_GT(ink[k - 1] / area[k - 1], ink[k] / area[k]) << "band " << k;
}

TEST(hatch_frame, lit_plane_gets_parallel_strokes_along_its_direction_field) {
  const MeshGeometry g = test::geometry_of({{make_plane(1.0, 4)}});
  Camera cam = test::look_at(g, {0.5, -2, 2}, glm::dvec3(0.0), 200, 200, 40.0);
  cam.orthographic = true;
  FrameOptions fo;
  fo.hatch.enabled = true;
  SceneRenderers renderers(g, fo);
  const DirectionImage dir = renderers.direction().render(cam);
  FrameResult fr = test::render(g, cam);
  const HatchFrame h = hatch_frame(renderers, g, cam, {1, 1, 1}, fr.frame.strokes(LayerKind::Lines), fo.hatch);
  ASSERT_GT(h.strokes.size(), 30u);
  const double field = dir.at(100, 100);
  for (const HatchStroke& s : h.strokes) {
    const glm::dvec2 d = s.b() - s.a();
    double a = degrees(std::atan2(-d.y, d.x)) - field;
    while (a > 90) a -= 180;
    while (a < -90) a += 180;
    EXPECT_LT(std::abs(a), 1.0);
  }
}

}  // namespace
}  // namespace inkline
