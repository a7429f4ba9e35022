// Plotter mode (src/plot/): overlaps drawn once (exact collinear cases), joins, the order
// against the input's and greedy's, and the frame re-laid by pen.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "core/tolerances.h"
#include "options/plot_options.h"
#include "plot/collect_pens.h"
#include "plot/join_paths.h"
#include "plot/order_paths.h"
#include "plot/plot_frame.h"
#include "plot/remove_overlaps.h"
#include "support/vpype_baseline.h"

namespace inkline {
namespace {

using plot::Polyline;
using V = glm::dvec2;

double total_length(const std::vector<Polyline>& paths) {
  double s = 0.0;
  for (const Polyline& p : paths) s += plot::polyline_length(p);
  return s;
}

size_t overlaps_in(const std::vector<Polyline>& paths) {
  return test::collinear_overlaps({std::vector<test::Line>(paths.begin(), paths.end())});
}

std::vector<Polyline> random_segments(uint64_t seed, size_t n, double size, double len) {
  SplitMix64 r(seed);
  std::vector<Polyline> out;
  for (size_t i = 0; i < n; ++i) {
    const V a(r.uniform01() * size, r.uniform01() * size);
    const double t = r.uniform01() * 6.283185307179586;
    out.push_back({a, a + len * V(std::cos(t), std::sin(t))});
  }
  return out;
}

// ----- overlaps ---------------------------------------------------------------------------

TEST(plot, a_path_drawn_twice_is_drawn_once) {
  const Polyline p = {{0, 0}, {10, 0}, {10, 7}};
  const plot::Overlaps o = plot::remove_overlaps({p, p});
  ASSERT_EQ(o.paths.size(), 1u);
  EXPECT_EQ(o.paths[0], p);
  EXPECT_EQ(o.pieces, 2u);
  EXPECT_DOUBLE_EQ(o.removed_px, 17.0);
}

TEST(plot, a_reversed_duplicate_is_drawn_once) {
  const Polyline p = {{0.1, 0.3}, {3.1, 1.3}, {5, 9}};
  const Polyline r(p.rbegin(), p.rend());
  const plot::Overlaps o = plot::remove_overlaps({p, r});
  ASSERT_EQ(o.paths.size(), 1u);
  EXPECT_EQ(o.paths[0], p);
}

TEST(plot, a_nested_piece_is_taken_out_and_a_containing_one_cut_round_it) {
  // On the slanted line y = x / 3, exactly: the short one inside the long one.
  const Polyline shorter = {{3, 1}, {6, 2}}, longer = {{0, 0}, {12, 4}};
  const plot::Overlaps a = plot::remove_overlaps({longer, shorter});
  ASSERT_EQ(a.paths.size(), 1u);
  EXPECT_EQ(a.paths[0], longer);
  const plot::Overlaps b = plot::remove_overlaps({shorter, longer});  // kept first: cut round it
  ASSERT_EQ(b.paths.size(), 3u);
  EXPECT_EQ(b.paths[0], shorter);
  EXPECT_EQ(b.paths[1], (Polyline{{0, 0}, {3, 1}}));
  EXPECT_EQ(b.paths[2], (Polyline{{6, 2}, {12, 4}}));
  EXPECT_DOUBLE_EQ(total_length(b.paths), plot::polyline_length(longer));
}

TEST(plot, partial_and_reversed_overlaps_keep_only_the_new_part) {
  const Polyline a = {{0, 0}, {4, 4}}, b = {{6, 6}, {2, 2}};  // b runs back over a's end
  const plot::Overlaps o = plot::remove_overlaps({a, b});
  ASSERT_EQ(o.paths.size(), 2u);
  EXPECT_EQ(o.paths[1], (Polyline{{6, 6}, {4, 4}}));
  EXPECT_EQ(overlaps_in(o.paths), 0u);
}

TEST(plot, touching_crossing_and_nearly_collinear_pieces_are_kept) {
  const Polyline a = {{0, 0}, {1, 0}}, touch = {{1, 0}, {2, 0}}, cross = {{0.5, -1}, {0.5, 1}};
  const Polyline near = {{0, 1e-12}, {1, 1e-12}};  // parallel, not on the line: both drawn
  const plot::Overlaps o = plot::remove_overlaps({a, touch, cross, near});
  EXPECT_EQ(o.paths.size(), 4u);
  EXPECT_EQ(o.pieces, 0u);
}

TEST(plot, a_path_folding_back_on_itself_is_drawn_once) {
  const plot::Overlaps o = plot::remove_overlaps({{{0, 0}, {5, 0}, {2, 0}, {2, 3}}});
  EXPECT_EQ(overlaps_in(o.paths), 0u);
  EXPECT_DOUBLE_EQ(total_length(o.paths), 8.0);
}

TEST(plot, no_overlap_is_left_among_many_random_collinear_pieces) {
  // Pieces on a few lines through integer points (so collinearity is exact), shuffled.
  SplitMix64 r(7);
  std::vector<Polyline> paths;
  for (int i = 0; i < 3000; ++i) {
    const int line = int(r.uniform01() * 5);
    const V d = std::vector<V>{{1, 0}, {0, 1}, {1, 1}, {3, 1}, {-2, 5}}[size_t(line)];
    const double t0 = std::floor(r.uniform01() * 200), t1 = t0 + 1 + std::floor(r.uniform01() * 20);
    const V o(line * 7.0, 3.0);
    paths.push_back(r.uniform01() < 0.5 ? Polyline{o + t0 * d, o + t1 * d} : Polyline{o + t1 * d, o + t0 * d});
  }
  const plot::Overlaps o = plot::remove_overlaps(paths);
  EXPECT_GT(o.pieces, 1000u);
  EXPECT_EQ(overlaps_in(o.paths), 0u);
  EXPECT_EQ(o.paths, plot::remove_overlaps(paths).paths);  // deterministic
}

TEST(plot, a_few_long_segments_do_not_crowd_the_grid) {
  // 20 000 short random pieces, each drawn twice, and long lines across them all: the cells
  // follow the short pieces, and every duplicate is still found.
  std::vector<Polyline> paths = random_segments(5, 20000, 1000.0, 1.0);
  const size_t n = paths.size();
  for (size_t i = 0; i < n; ++i) paths.push_back(paths[i]);
  for (int k = 0; k < 4; ++k) paths.push_back({{0.0, 250.0 * k}, {1e6, 250.0 * k + 3}});
  const plot::Overlaps o = plot::remove_overlaps(paths);  // its time: tests/bench/plot_bench.cpp
  EXPECT_EQ(o.pieces, n);
  EXPECT_EQ(o.paths.size(), n + 4);
}

// ----- joins ------------------------------------------------------------------------------

TEST(plot, paths_are_joined_end_to_end_reversing_where_needed) {
  const Polyline a = {{0, 0}, {1, 0}}, b = {{2, 0}, {1, 0}}, c = {{2, 0}, {2, 1}};
  const plot::Joined j = plot::join_paths({a, b, c}, 0.0);
  ASSERT_EQ(j.paths.size(), 1u);
  EXPECT_EQ(j.joins, 2u);
  EXPECT_EQ(j.paths[0], (Polyline{{0, 0}, {1, 0}, {2, 0}, {2, 1}}));
}

TEST(plot, ends_within_the_tolerance_are_bridged_and_others_not) {
  const Polyline a = {{0, 0}, {1, 0}}, b = {{1.05, 0}, {2, 0}}, c = {{2.5, 0}, {3, 0}};
  const plot::Joined j = plot::join_paths({a, b, c}, 0.1);
  ASSERT_EQ(j.paths.size(), 2u);
  EXPECT_EQ(j.paths[0], (Polyline{{0, 0}, {1, 0}, {1.05, 0}, {2, 0}}));
  EXPECT_EQ(j.paths[1], c);
}

TEST(plot, the_nearest_ends_join_first_and_closed_paths_stay_alone) {
  // a's end is 0.05 from b and 0.02 from c: c wins; b stays alone. The loop is never joined.
  const Polyline a = {{0, 0}, {1, 0}}, b = {{1.05, 0}, {1.05, -1}}, c = {{1.0, 0.02}, {1, 1}};
  const Polyline loop = {{0, 0}, {0, -1}, {-1, -1}, {0, 0}};
  const plot::Joined j = plot::join_paths({a, b, c, loop}, 0.1);
  ASSERT_EQ(j.paths.size(), 3u);
  EXPECT_EQ(j.paths[0], (Polyline{{0, 0}, {1, 0}, {1.0, 0.02}, {1, 1}}));
  EXPECT_EQ(j.paths[1], b);
  EXPECT_EQ(j.paths[2], loop);
}

TEST(plot, a_ring_of_paths_joins_into_one_path_not_a_cycle) {
  const Polyline a = {{0, 0}, {1, 0}}, b = {{1, 0}, {1, 1}}, c = {{1, 1}, {0, 0}};
  const plot::Joined j = plot::join_paths({a, b, c}, 0.0);
  ASSERT_EQ(j.paths.size(), 1u);
  EXPECT_EQ(j.joins, 2u);
  EXPECT_EQ(j.paths[0].size(), 4u);
}

// ----- order ------------------------------------------------------------------------------

TEST(plot, the_order_is_never_worse_than_the_input_greedy_or_vpype) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const std::vector<Polyline> paths = random_segments(seed, 50 + 40 * seed, 500.0, 8.0);
    const plot::Ordered o = plot::order_paths(paths, V(0.0));
    EXPECT_LE(o.travel_px, o.travel_before_px) << seed;
    EXPECT_LE(o.travel_px, o.travel_greedy_px) << seed;
    EXPECT_NEAR(o.travel_px, plot::pen_up_px(o.paths, V(0.0)), 1e-6 * o.travel_px) << seed;
    const double vpype = test::pen_up_travel(test::vpype_linesort({paths.begin(), paths.end()}));
    EXPECT_NEAR(o.travel_greedy_px, vpype, 1e-9 * vpype) << seed;  // the same greedy
    EXPECT_LT(o.travel_px, 0.9 * vpype) << seed;
    EXPECT_EQ(o.paths.size(), paths.size());
    EXPECT_DOUBLE_EQ(total_length(o.paths), total_length(paths));
  }
}

TEST(plot, the_order_matches_the_optimum_of_a_small_line) {
  // Unit segments along x at 0, 10, 20, …, given backwards and shuffled: best is left to
  // right, travel 9 gaps of 9 from home at the first segment's start.
  std::vector<Polyline> paths;
  for (int i : {5, 2, 9, 0, 7, 3, 8, 1, 6, 4}) paths.push_back({{10.0 * i + 1, 0}, {10.0 * i, 0}});
  const plot::Ordered o = plot::order_paths(paths, V(0.0));
  EXPECT_DOUBLE_EQ(o.travel_px, 81.0);
}

TEST(plot, the_order_is_deterministic_on_many_paths) {
  // Its time (no timing is asserted here): tests/bench/plot_bench.cpp.
  const std::vector<Polyline> paths = random_segments(99, 20000, 2000.0, 5.0);
  const plot::Ordered a = plot::order_paths(paths, V(0.0));
  EXPECT_LT(a.travel_px, 0.9 * a.travel_greedy_px);
  EXPECT_EQ(a.paths, plot::order_paths(paths, V(0.0)).paths);
}

// ----- the frame --------------------------------------------------------------------------

Stroke line(std::vector<V> pts, double width = 1.5, Rgba c = {}) {
  Stroke s;
  s.points = std::move(pts);
  s.width = width;
  s.color = c;
  return s;
}

TEST(plot, an_empty_frame_plots_to_an_empty_frame) {
  Frame f;
  f.width = 300;
  const PlotFrame p = plot_frame(f, {});
  EXPECT_TRUE(p.frame.layers.empty());
  EXPECT_EQ(p.frame.width, 300);
  EXPECT_EQ(p.counts.paths, 0u);
  EXPECT_EQ(p.counts.pen_up_mm, 0.0);
}

TEST(plot, one_layer_per_pen_opaque_and_in_the_order_first_drawn) {
  Frame f;
  Layer hatch = make_layer(LayerKind::Hatching, "hatching");
  hatch.strokes.push_back(line({{0, 0}, {5, 5}}, 1.0, {0, 0, 0, 0.4}));
  f.add_layer(std::move(hatch));
  Layer lines = make_layer(LayerKind::Lines, "lines");
  lines.strokes.push_back(line({{10, 0}, {20, 0}}));
  lines.strokes.push_back(line({{30, 0}, {40, 0}}, 1.5, {1, 0, 0, 1}));
  lines.strokes.push_back(line({{20, 0}, {30, 0}}));
  lines.strokes.push_back(line({{50, 50}}));  // a single point draws nothing
  f.add_layer(std::move(lines));
  const PlotFrame p = plot_frame(f, {});
  ASSERT_EQ(p.frame.layers.size(), 3u);
  EXPECT_EQ(p.frame.layers[0].name, "pen-1");
  EXPECT_EQ(p.frame.layers[0].kind, LayerKind::Hatching);
  EXPECT_EQ(p.frame.layers[0].strokes[0].color.a, 1.0);
  EXPECT_EQ(p.frame.layers[1].name, "pen-2");
  ASSERT_EQ(p.frame.layers[1].strokes.size(), 1u);  // the two black pieces joined
  EXPECT_EQ(p.frame.layers[1].strokes[0].points, (Polyline{{10, 0}, {20, 0}, {30, 0}}));
  EXPECT_EQ(p.frame.layers[2].strokes[0].color.r, 1.0);
  EXPECT_EQ(p.counts.strokes, 4u);
  EXPECT_EQ(p.counts.paths, 3u);
  EXPECT_EQ(p.counts.joins, 1u);
  // pen-up: 0 for the hatching (home is its start); 10 to pen 2; 30 to pen 3.
  EXPECT_DOUBLE_EQ(p.counts.pen_up_mm, 40.0 * f.mm_per_px);
  EXPECT_NEAR(p.counts.pen_down_mm, (std::sqrt(50.0) + 30.0) * f.mm_per_px, 1e-12);
  const auto named = plot_count_list(p.counts);  // the three first, for counts.plot
  ASSERT_GE(named.size(), 3u);
  EXPECT_EQ(named[0], (std::pair<std::string, double>{"pen_down_mm", p.counts.pen_down_mm}));
  EXPECT_EQ(named[1], (std::pair<std::string, double>{"pen_up_mm", p.counts.pen_up_mm}));
  EXPECT_EQ(named[2], (std::pair<std::string, double>{"paths", 3.0}));
}

TEST(plot, curves_dashes_and_fills_become_pen_down_polylines) {
  Frame f;
  Layer l = make_layer(LayerKind::Lines, "lines");
  Stroke curve = line({{0, 0}, {30, 60}, {70, 60}, {100, 0}});
  curve.cubic = true;
  l.strokes.push_back(curve);
  Stroke dashed = line({{0, 100}, {100, 100}});
  dashed.dash = {10, 10};
  dashed.dash_offset = 5;
  l.strokes.push_back(dashed);
  Stroke fill = line({{200, 0}, {210, 0}, {210, 10}});
  fill.paint = Paint::Fill;
  l.strokes.push_back(fill);
  f.add_layer(std::move(l));
  const PlotFrame p = plot_frame(f, {});
  EXPECT_EQ(p.counts.dashes, 6u);  // 5 into a dash of 10: 0-5, 15-25, 35-45, …, 95-100
  EXPECT_EQ(p.counts.fills_outlined, 1u);
  EXPECT_EQ(p.counts.paths, 8u);  // the curve, the dashes, the outline
  for (const Layer& layer : p.frame.layers)
    for (const Stroke& s : layer.strokes) {
      EXPECT_FALSE(s.cubic);
      EXPECT_TRUE(s.dash.empty());
      EXPECT_EQ(s.paint, Paint::Stroke);
    }
  // The curve's polyline stays within the flattening tolerance of the curve's points.
  const Polyline flat = plot::flatten_cubic(curve.points, tol::kPlotFlattenPx);
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0, u = 1 - t;
    const V q = u * u * u * curve.points[0] + 3 * u * u * t * curve.points[1] + 3 * u * t * t * curve.points[2] +
                t * t * t * curve.points[3];
    double best = INFINITY;
    for (size_t i = 1; i < flat.size(); ++i) {
      const V d = flat[i] - flat[i - 1];
      const double s = std::clamp(glm::dot(q - flat[i - 1], d) / glm::dot(d, d), 0.0, 1.0);
      best = std::min(best, glm::length(q - flat[i - 1] - s * d));
    }
    EXPECT_LE(best, tol::kPlotFlattenPx);
  }
}

TEST(plot, dashes_follow_svgs_pattern_and_offset) {
  const auto d = plot::cut_dashes({{0, 0}, {10, 0}, {10, 10}}, {3}, 1.0);  // [3] means 3 on, 3 off
  ASSERT_EQ(d.size(), 4u);  // 0-2, 5-8, 11-14, 17-20 along the arc
  EXPECT_EQ(d[0], (Polyline{{0, 0}, {2, 0}}));
  EXPECT_EQ(d[1], (Polyline{{5, 0}, {8, 0}}));
  EXPECT_EQ(d[2], (Polyline{{10, 1}, {10, 4}}));
  EXPECT_EQ(d[3], (Polyline{{10, 7}, {10, 10}}));
}

TEST(plot, dashes_listed_one_by_one_are_cut_where_the_file_draws_them) {
  // Held dashes (docs/styles.md): every dash and gap listed, the last gap past the end.
  const auto d = plot::cut_dashes({{0, 0}, {40, 0}}, {8, 4, 8, 10, 8, 30}, 6.0);
  ASSERT_EQ(d.size(), 3u);  // 6 into the first dash: 0-2, 6-14, 24-32
  EXPECT_EQ(d[0], (Polyline{{0, 0}, {2, 0}}));
  EXPECT_EQ(d[1], (Polyline{{6, 0}, {14, 0}}));
  EXPECT_EQ(d[2], (Polyline{{24, 0}, {32, 0}}));
}

TEST(plot, huge_coordinates_and_dots_have_a_defined_result) {
  Frame f;
  Layer l = make_layer(LayerKind::Lines, "lines");
  l.strokes.push_back(line({{1e300, -1e300}, {-1e300, 1e300}}));
  l.strokes.push_back(line({{1e12, 1e12}, {1e12 + 1, 1e12}}));
  l.strokes.push_back(line({{1e12, 1e12}, {1e12 + 1, 1e12}}));  // a duplicate
  l.strokes.push_back(line({{5, 5}, {5, 5}}));                  // a dot: the pen goes down once
  f.add_layer(std::move(l));
  const PlotFrame p = plot_frame(f, {});
  EXPECT_EQ(p.counts.paths, 3u);
  EXPECT_EQ(p.counts.overlap_pieces, 1u);
  for (const Stroke& s : p.frame.layers[0].strokes)
    for (const V& v : s.points) EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
}

TEST(plot, plotter_styles_fall_back_to_centerlines_and_drop_opacity) {
  StyleOptions style;
  style.styles = style_preset("brush");
  style.per_mesh[0] = style_preset("ink");
  style.styles.crease.color.a = 0.3;
  style.styles.silhouette.alpha_fade = 0.5;
  HatchOptions hatch;
  plotter_styles(style, hatch);
  for (const KindStyles* k : {&style.styles, &style.per_mesh[0]})
    for (const Style* s : {&k->silhouette, &k->border, &k->crease}) {
      EXPECT_EQ(s->mode, StrokeMode::Centerline);
      EXPECT_EQ(s->color.a, 1.0);
      EXPECT_EQ(s->alpha_fade, 0.0);
      EXPECT_FALSE(s->has_bands());
    }
  EXPECT_EQ(hatch.fade, HatchFade::Off);
}

}  // namespace
}  // namespace inkline
