// Strokes from paths: modes, taper, wiggle bounds, bands, cues, clean outlines, determinism.
#include "stylize/stylize_paths.h"

#include <cmath>

#include <gtest/gtest.h>

#include "geom/predicates.h"
#include "stylize/clean_outline.h"
#include "stylize/stroke_ops.h"

using namespace inkline;

namespace {

Path line_path(std::vector<glm::dvec2> pts, bool closed = false) {
  Path p;
  p.points = std::move(pts);
  p.depth.assign(p.points.size(), 0.5);
  p.closed = closed;
  p.kind = EdgeKind::Silhouette;
  return p;
}

// Distance from q to the polyline.
double distance_to(const std::vector<glm::dvec2>& line, glm::dvec2 q) {
  double best = 1e300;
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const glm::dvec2 a = line[i], d = line[i + 1] - a;
    const double t = std::clamp(glm::dot(q - a, d) / glm::dot(d, d), 0.0, 1.0);
    best = std::min(best, glm::length(a + d * t - q));
  }
  return best;
}

}  // namespace

TEST(stylize_path, plain_style_is_the_input_polyline) {
  std::vector<Stroke> out;
  const Path p = line_path({{1, 2}, {5, 2}, {5, 9}});
  stylize_path(p, Style{}, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].points, p.points);
  EXPECT_EQ(out[0].paint, Paint::Stroke);
  EXPECT_DOUBLE_EQ(out[0].width, 1.5);
  EXPECT_FALSE(out[0].cubic);
}

TEST(stylize_path, two_vertex_outline_is_a_rectangle) {
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 4.0;
  std::vector<Stroke> out;
  stylize_path(line_path({{0, 0}, {10, 0}}), s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].paint, Paint::Fill);
  EXPECT_TRUE(out[0].closed);
  EXPECT_EQ(out[0].points, (std::vector<glm::dvec2>{{0, 2}, {10, 2}, {10, -2}, {0, -2}}));
}

TEST(stylize_path, degenerate_paths_make_no_stroke) {
  Style s;
  s.mode = StrokeMode::Outline;
  std::vector<Stroke> out;
  stylize_path(line_path({{3, 3}, {3, 3}, {3, 3}}), s, nullptr, nullptr, false, out);
  stylize_path(line_path({{3, 3}}), s, nullptr, nullptr, false, out);
  stylize_path(line_path({}), s, nullptr, nullptr, false, out);
  EXPECT_TRUE(out.empty());
}

TEST(stylize_path, extension_taper_adds_round_caps_beyond_the_ends) {
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 2.0;
  s.taper = TaperMode::Extend;
  s.taper_length_px = 1.0;
  std::vector<Stroke> out;
  stylize_path(line_path({{0, 0}, {10, 0}}), s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 1u);
  double xmin = 1e9, xmax = -1e9;
  for (auto q : out[0].points) {
    xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
    // Every outline point is at most the half width from the centre segment: a round cap.
    EXPECT_LE(distance_to({{0, 0}, {10, 0}}, q), 1.0 + 1e-9);
  }
  EXPECT_DOUBLE_EQ(xmin, -1.0);
  EXPECT_DOUBLE_EQ(xmax, 11.0);
  EXPECT_TRUE(geom::polygon_is_simple(out[0].points));
}

TEST(stylize_path, inside_taper_thins_to_a_point) {
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 4.0;
  s.taper = TaperMode::Inside;
  s.taper_length_px = 5.0;
  std::vector<Stroke> out;
  stylize_path(line_path({{0, 0}, {20, 0}}), s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 1u);
  double ymax = 0;
  for (auto q : out[0].points) ymax = std::max(ymax, q.y);
  EXPECT_DOUBLE_EQ(ymax, 2.0);  // full width in the middle
  // The ends are tips: (0,0) and (20,0) are vertices of the outline.
  EXPECT_NE(std::find(out[0].points.begin(), out[0].points.end(), glm::dvec2(0, 0)), out[0].points.end());
  EXPECT_NE(std::find(out[0].points.begin(), out[0].points.end(), glm::dvec2(20, 0)), out[0].points.end());
}

TEST(stylize_path, wiggle_stays_within_amplitude_and_is_deterministic) {
  for (int pattern = 0; pattern < 2; ++pattern) {
    Style s;
    s.wiggle_amplitude_px = 1.5;
    s.wiggle_period_px = 20.0;
    if (pattern) s.wiggle_pattern = {{0.0, 0.0}, {1.0, 0.5}, {-1.0, -0.5}, {0.3, 0.0}};
    const Path p = line_path({{0, 0}, {100, 0}, {100, 60}});
    std::vector<Stroke> a, b;
    stylize_path(p, s, nullptr, nullptr, false, a);
    stylize_path(p, s, nullptr, nullptr, false, b);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].points, b[0].points);  // same content, same seed, same stroke
    EXPECT_TRUE(a[0].cubic);
    double most = 0.0;
    for (size_t i = 0; i < a[0].points.size(); i += 3)  // the Bézier chain's on-curve points
      most = std::max(most, distance_to(p.points, a[0].points[i]));
    EXPECT_LE(most, 1.5 + 1e-9);
    EXPECT_GT(most, 0.5);  // it does wiggle
    // Another first point, another seed: a different wiggle.
    Path q = p;
    q.points[0].y += 0.5;
    std::vector<Stroke> c;
    stylize_path(q, s, nullptr, nullptr, false, c);
    EXPECT_NE(c[0].points[3], a[0].points[3]);
  }
}

TEST(stylize_path, fade_cuts_the_outline_into_bands_of_falling_alpha) {
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 2.0;
  s.alpha_fade = 0.8;
  s.max_bands = 4;
  s.min_band_px = 1.0;
  std::vector<Stroke> out;
  stylize_path(line_path({{0, 0}, {40, 0}}), s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 4u);
  for (int b = 0; b < 4; ++b) {
    EXPECT_NEAR(out[b].color.a, 1.0 - 0.8 * (b + 0.5) / 4, 1e-12);
    double xmin = 1e9, xmax = -1e9;
    for (auto q : out[b].points) xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
    EXPECT_NEAR(xmin, 10.0 * b, 1e-9);  // bands abut at 10, 20, 30
    EXPECT_NEAR(xmax, 10.0 * (b + 1), 1e-9);
  }
}

TEST(stylize_path, texture_profile_sets_band_alpha) {
  Style s;
  s.mode = StrokeMode::Outline;
  s.texture_alpha = {1.0, 0.0};  // fades linearly from 1 to 0 over the stroke
  s.max_bands = 2;
  s.min_band_px = 1.0;
  std::vector<Stroke> out;
  stylize_path(line_path({{0, 0}, {10, 0}}), s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].color.a, 0.75, 1e-12);
  EXPECT_NEAR(out[1].color.a, 0.25, 1e-12);
}

TEST(stylize_path, depth_cue_widens_the_front) {
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 2.0;
  s.depth_cue = 0.5;
  Path p = line_path({{0, 0}, {10, 0}});
  p.depth = {0.1, 0.9};
  MeshCue cue{0.1, 0.9, 1.0};
  std::vector<Stroke> out;
  stylize_path(p, s, &cue, &cue, false, out);
  ASSERT_EQ(out.size(), 1u);
  // Rib at x = 0 (front): 1 * 1.5; at x = 10 (back): 1 * 0.5.
  double y0 = 0, y10 = 0;
  for (auto q : out[0].points) {
    if (q.x == 0.0) y0 = std::max(y0, q.y);
    if (q.x == 10.0) y10 = std::max(y10, q.y);
  }
  EXPECT_NEAR(y0, 1.5, 1e-12);
  EXPECT_NEAR(y10, 0.5, 1e-12);
}

TEST(stylize_path, closed_path_outline_is_a_ring_and_clean_pieces_are_simple) {
  Style s;
  s.mode = StrokeMode::Outline;
  s.width_px = 3.0;
  const Path ring = line_path({{0, 0}, {30, 0}, {30, 30}, {0, 30}}, true);
  std::vector<Stroke> plain, clean;
  stylize_path(ring, s, nullptr, nullptr, false, plain);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_FALSE(geom::polygon_is_simple(plain[0].points));  // touches itself at the seam
  stylize_path(ring, s, nullptr, nullptr, true, clean);
  ASSERT_GE(clean.size(), 2u);
  for (const Stroke& st : clean) EXPECT_TRUE(geom::polygon_is_simple(st.points));
}

TEST(clean_outline, u_turn_becomes_simple) {
  // A hairpin: the outline of a thick stroke overlaps itself at the turn.
  std::vector<glm::dvec2> pts = {{0, 0}, {20, 0}, {20, 1}, {0, 1}};
  std::vector<double> half(pts.size(), 2.0);
  const std::vector<glm::dvec2> r = ribs(pts, half, false, 2.0);
  std::vector<glm::dvec2> left, right;
  for (size_t i = 0; i < pts.size(); ++i) left.push_back(pts[i] + r[i]), right.push_back(pts[i] - r[i]);
  EXPECT_FALSE(geom::polygon_is_simple(outline_polygon(left, right)));
  const auto polys = clean_outline(left, right);
  ASSERT_FALSE(polys.empty());
  for (const auto& poly : polys) EXPECT_TRUE(geom::polygon_is_simple(poly));
}

TEST(stylize_paths, style_per_mesh_and_kind) {
  StyleOptions opt;
  opt.enabled = true;
  opt.styles.crease.width_px = 0.5;
  Style wide;
  wide.width_px = 7.0;
  opt.per_mesh[1] = KindStyles::all(wide);
  std::vector<Path> paths = {line_path({{0, 0}, {5, 0}}), line_path({{0, 0}, {5, 0}}),
                             line_path({{0, 0}, {5, 0}})};
  paths[1].kind = EdgeKind::Crease;
  paths[2].mesh = 1;
  const std::vector<Stroke> out = stylize_paths(paths, StyleFrame{}, StyleFrame{}, opt);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_DOUBLE_EQ(out[0].width, 1.5);
  EXPECT_DOUBLE_EQ(out[1].width, 0.5);
  EXPECT_DOUBLE_EQ(out[2].width, 7.0);
  EXPECT_EQ(out[1].kind, EdgeKind::Crease);
}

// Periodic patterns with the phase a coherent sequence gives (Path::phase).
TEST(stylize_path, dashes_are_one_path_with_the_phase_in_its_offset) {
  Style s = style_preset("dashed").silhouette;
  Path p = line_path({{0, 0}, {50, 0}, {100, 0}});
  p.phase = {3.0, 53.0, 103.0};  // non-stretching: 3 px into the pattern at the start
  std::vector<Stroke> out;
  stylize_path(p, s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_EQ(out[0].dash, (std::vector<double>{8.0, 8.0}));
  // A dash is centred on each multiple of 16: the pattern starts 3 + 4 px into its first dash.
  EXPECT_DOUBLE_EQ(out[0].dash_offset, 7.0);
  // The same screen points with the phase one period on: the same drawing.
  p.phase = {19.0, 69.0, 119.0};
  std::vector<Stroke> again;
  stylize_path(p, s, nullptr, nullptr, false, again);
  EXPECT_DOUBLE_EQ(again[0].dash_offset, 7.0);
}

TEST(stylize_path, dashes_at_the_patterns_pace_with_uneven_gaps_list_every_dash_and_gap) {
  // Held centres (PhaseCarry::Centres) at 10 and 40: the phase runs at the pattern's pace
  // within 4 px of each and beyond, the 22 px gap between takes up the spacing.
  Style s = style_preset("dashed").silhouette;
  Path p = line_path({{0, 0}, {6, 0}, {14, 0}, {36, 0}, {44, 0}, {60, 0}});
  p.phase = {10.0, 12.0, 20.0, 28.0, 36.0, 52.0};
  std::vector<Stroke> out;
  stylize_path(p, s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 1u);
  // Dashes centred at 10, 40 and 56 (phase 48, one period on); the last gap runs past the end.
  ASSERT_EQ(out[0].dash.size(), 6u);
  const std::vector<double> want = {8, 22, 8, 8, 8, 20};
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(out[0].dash[i], want[i], 1e-9) << i;
  // The pattern starts at the first dash's start, 6 px into the line: offset 74 − 6.
  EXPECT_NEAR(out[0].dash_offset, 68.0, 1e-9);
  EXPECT_EQ(out[0].points.size(), p.points.size());
}

TEST(stylize_path, a_ring_of_dashes_at_the_patterns_pace_lists_one_lap) {
  // A 160 px ring with centres every 16 px from s = 8 to 136, and one gap of 24 px round its
  // return (the phase runs at the pattern's pace but from s = 140 to 164, past the start).
  Style s = style_preset("dashed").silhouette;
  Path p = line_path({{0, 0}, {4, 0}, {40, 0}, {40, 40}, {0, 40}, {0, 20}}, true);
  p.phase = {4.0 + 20.0 / 3.0, 12.0, 48.0, 88.0, 128.0, 148.0, 148.0 + 20.0 / 3.0};
  std::vector<Stroke> out;
  stylize_path(p, s, nullptr, nullptr, false, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].closed);
  std::vector<double> want;
  for (int k = 0; k < 8; ++k) want.insert(want.end(), {8.0, 8.0});
  want.insert(want.end(), {8.0, 24.0});  // the lap: 160 px
  ASSERT_EQ(out[0].dash.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(out[0].dash[i], want[i], 1e-9) << i;
  EXPECT_NEAR(out[0].dash_offset, 156.0, 1e-9);  // the first dash starts at s = 4
}

TEST(stylize_path, stretching_dashes_are_each_their_own_path_at_their_phase) {
  Style s = style_preset("dashed").silhouette;
  Path p = line_path({{0, 0}, {40, 0}, {80, 0}});
  p.phase = {0.0, 48.0, 96.0};  // the pattern stretched: a period of 16 px of phase is 13.3 px
  std::vector<Stroke> out;
  stylize_path(p, s, nullptr, nullptr, false, out);
  ASSERT_GE(out.size(), 6u);
  for (const Stroke& st : out) {
    EXPECT_TRUE(st.dash.empty());
    const double len = glm::length(st.points.back() - st.points.front());
    EXPECT_LE(len, 8.0 * 80.0 / 96.0 + 1e-9);  // 8 px of phase
    // Each dash centred on a multiple of 16 of phase, i.e. of 40/3 px here (the end ones cut).
    const double mid = (st.points.back().x + st.points.front().x) * 0.5;
    const double k = mid / (40.0 / 3.0);
    if (len > 6.0) {
      EXPECT_NEAR(k, std::round(k), 1e-9);
    }
  }
}

TEST(stylize_path, a_repeating_texture_follows_the_phase) {
  Style s;
  s.mode = StrokeMode::Centerline;
  s.texture_alpha = {0.0, 1.0};  // 0 at the start of each period, 1 at its end
  s.texture_period_px = 16.0;
  s.min_band_px = 4.0;
  Path p = line_path({{0, 0}, {64, 0}});
  p.phase = {0.0, 64.0};
  std::vector<Stroke> a;
  stylize_path(p, s, nullptr, nullptr, false, a);
  ASSERT_EQ(a.size(), 16u);  // 4 bands a period, 4 periods
  for (size_t b = 0; b < a.size(); ++b) {
    EXPECT_NEAR(a[b].points.front().x, 4.0 * double(b), 1e-9);
    EXPECT_NEAR(a[b].color.a, (double(b % 4) + 0.5) / 4.0, 1e-9);  // the profile at the band's phase
  }
  // Shifted on screen with its phase: the bands move with it, same opacities.
  Path q = line_path({{5, 0}, {69, 0}});
  q.phase = {5.0, 69.0};
  std::vector<Stroke> b;
  stylize_path(q, s, nullptr, nullptr, false, b);
  ASSERT_GE(b.size(), 16u);
  for (const Stroke& st : b) {
    const double mid_phase = (st.points.front().x + st.points.back().x) * 0.5;
    const double f = std::fmod(mid_phase, 16.0) / 16.0;
    EXPECT_NEAR(st.color.a, f, 1e-9);
  }
}
