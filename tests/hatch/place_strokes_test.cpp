// Placement on synthetic images (no GL): parallel strokes along a constant direction field,
// uniform spacing on a uniform tone, lines stop strokes, background gets none, determinism,
// and the previous-frame hook.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "hatch/carry_strokes.h"
#include "hatch/final_strokes.h"
#include "hatch/place_strokes.h"
#include "hatch/tone_error.h"

#include <cstdio>
#include "raster/silhouette_image.h"

namespace inkline {
namespace {

struct Images {
  ToneImage tone;
  DirectionImage dir;
  SilhouetteImage lines;
};

// w × h, tone(x, y), object(x, y), a constant direction.
template <class Tone, class Obj>
Images make(int w, int h, Tone tone, Obj obj, float angle_deg) {
  Images im;
  im.tone.width = im.dir.width = im.lines.width = w;
  im.tone.height = im.dir.height = im.lines.height = h;
  const size_t n = size_t(w) * size_t(h);
  im.tone.tone.assign(n, 255);
  im.tone.object.assign(n, 0);
  im.dir.angle_deg.assign(n, angle_deg);
  im.lines.line.assign(n, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (obj(x, y)) {
        im.tone.object[size_t(y) * w + x] = 1;
        im.tone.tone[size_t(y) * w + x] = uint8_t(tone(x, y));
      }
  return im;
}

double chord_angle_deg(const HatchStroke& s) {
  const glm::dvec2 d = s.b() - s.a();
  double a = std::atan2(-d.y, d.x) * 180.0 / kPi;
  if (a > 90) a -= 180;
  if (a < -90) a += 180;
  return a;
}

TEST(place_strokes, constant_direction_gives_parallel_strokes) {
  Images im = make(160, 120, [](int, int) { return 140; }, [](int, int) { return true; }, 30.0f);
  const HatchPlacement p = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  ASSERT_GT(p.strokes.size(), 100u);
  for (const HatchStroke& s : p.strokes) EXPECT_NEAR(chord_angle_deg(s), 30.0, 0.5);
}

TEST(place_strokes, uniform_tone_is_uniformly_spaced) {
  // Horizontal strokes on a uniform tone: the spacing between neighbouring strokes (distance
  // from each stroke's centre to the nearest other stroke crossing its vertical) varies little.
  Images im = make(200, 200, [](int, int) { return 150; }, [](int, int) { return true; }, 0.0f);
  const HatchPlacement p = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  ASSERT_GT(p.strokes.size(), 100u);
  std::vector<double> gaps;
  for (const HatchStroke& s : p.strokes) {
    if (s.centre.x < 20 || s.centre.x > 180 || s.centre.y < 20 || s.centre.y > 180) continue;
    double best = 1e9;
    for (const HatchStroke& o : p.strokes) {
      if (&o == &s || o.a().x > s.centre.x || o.b().x < s.centre.x) continue;
      best = std::min(best, std::abs(o.centre.y - s.centre.y));
    }
    if (best < 1e9) gaps.push_back(best);
  }
  ASSERT_GT(gaps.size(), 50u);
  double mean = 0, var = 0;
  for (double g : gaps) mean += g;
  mean /= gaps.size();
  for (double g : gaps) var += (g - mean) * (g - mean);
  const double cv = std::sqrt(var / gaps.size()) / mean;
  EXPECT_GT(mean, 1.0);
  EXPECT_LT(cv, 0.35) << "mean gap " << mean;
  // Ink per 50 px block: within 25 % of the mean.
  std::vector<double> ink(16, 0.0);
  for (const HatchStroke& s : p.strokes)
    for (const glm::dvec2& q : s.path) ink[size_t(int(q.y) / 50) * 4 + size_t(int(q.x) / 50)] += 1.0;
  double m = 0;
  for (double v : ink) m += v / 16;
  for (double v : ink) EXPECT_NEAR(v, m, 0.25 * m);
}

TEST(place_strokes, darker_tone_gets_more_ink) {
  Images im = make(240, 80, [](int x, int) { return 40 + (x / 60) * 50; }, [](int, int) { return true; }, 90.0f);
  const HatchPlacement p = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  std::vector<double> ink(4, 0.0);
  for (const HatchStroke& s : p.strokes) ink[size_t(s.centre.x / 60)] += s.length;
  for (int k = 1; k < 4; ++k) EXPECT_GT(ink[k - 1], ink[k]) << "band " << k;
}

TEST(place_strokes, no_strokes_on_background_or_white) {
  // A disc of dark tone with a white half: strokes only on the dark half of the disc.
  auto in_disc = [](int x, int y) { return (x - 80) * (x - 80) + (y - 80) * (y - 80) < 60 * 60; };
  Images im = make(160, 160, [](int x, int) { return x < 80 ? 60 : 255; }, in_disc, 45.0f);
  const HatchPlacement p = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  ASSERT_GT(p.strokes.size(), 20u);
  const Layer layer = final_strokes(p.strokes, im.lines, im.tone, HatchOptions{});
  for (const Stroke& s : layer.strokes)
    for (const glm::dvec2& q : stroke_polyline(s)) {
      EXPECT_TRUE(im.tone.on_object(int(q.x), int(q.y))) << q.x << "," << q.y;
      EXPECT_LT(q.x, 80.0 + 2.0);
    }
}

TEST(place_strokes, strokes_stop_at_lines) {
  Images im = make(120, 60, [](int, int) { return 80; }, [](int, int) { return true; }, 0.0f);
  mark_segment(im.lines, {60.2, -1.0}, {59.7, 61.0});
  const HatchPlacement p = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  ASSERT_GT(p.strokes.size(), 20u);
  const Layer layer = final_strokes(p.strokes, im.lines, im.tone, HatchOptions{});
  for (const Stroke& s : layer.strokes) {
    const auto pl = stroke_polyline(s);
    for (size_t i = 1; i < pl.size(); ++i)
      for_each_supercover_pixel(pl[i - 1], pl[i], 120, 60, [&](int x, int y) {
        EXPECT_FALSE(im.lines.at(x, y));
        return true;
      });
  }
}

TEST(place_strokes, rejects_short_strokes_and_stops_at_tolerance) {
  Images im = make(80, 80, [](int, int) { return 100; }, [](int, int) { return true; }, 0.0f);
  HatchOptions opt;
  opt.min_length_px = 1000;
  HatchPlacement p = place_strokes(im.tone, im.dir, im.lines, opt);
  EXPECT_EQ(p.strokes.size(), 0u);
  EXPECT_EQ(p.rejected, size_t(80 * 80));
  EXPECT_NEAR(p.tone_error, 155.0, 1e-9);  // difference image unchanged
  opt = HatchOptions{};
  opt.tolerance = 156;  // every difference (155) is below: nothing to do
  p = place_strokes(im.tone, im.dir, im.lines, opt);
  EXPECT_EQ(p.strokes.size(), 0u);
  EXPECT_EQ(p.rejected, 0u);
}

TEST(place_strokes, same_inputs_same_strokes) {
  Images im = make(120, 100, [](int x, int y) { return (x * 7 + y * 3) % 200; }, [](int, int) { return true; }, 20.0f);
  const HatchPlacement a = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  const HatchPlacement b = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  const Layer la = final_strokes(a.strokes, im.lines, im.tone, HatchOptions{});
  const Layer lb = final_strokes(b.strokes, im.lines, im.tone, HatchOptions{});
  for (size_t i = 0; i < la.strokes.size(); ++i) {
    ASSERT_EQ(la.strokes[i].points.size(), lb.strokes[i].points.size());
    for (size_t k = 0; k < la.strokes[i].points.size(); ++k)
      EXPECT_EQ(la.strokes[i].points[k], lb.strokes[i].points[k]);
  }
  for (const HatchStroke& s : a.strokes)
    EXPECT_EQ(s.seed, hatch_seed(int(s.centre.x), int(s.centre.y)));
  EXPECT_NE(hatch_seed(10, 11), hatch_seed(11, 10));
}

TEST(place_strokes, previous_strokes_are_placed_again_first) {
  Images im = make(120, 100, [](int x, int) { return 60 + x; }, [](int, int) { return true; }, 10.0f);
  const HatchPlacement first = place_strokes(im.tone, im.dir, im.lines, HatchOptions{});
  ASSERT_GT(first.strokes.size(), 20u);
  // Same images and no growth: every previous stroke is rebuilt exactly, in order, before any
  // new one.
  HatchOptions still;
  still.carry_growth_px = 0.0;
  const HatchPlacement again = place_strokes(im.tone, im.dir, im.lines, still, &first.strokes);
  EXPECT_EQ(again.carry.kept, first.strokes.size());
  for (size_t i = 0; i < first.strokes.size(); ++i) {
    EXPECT_EQ(again.strokes[i].path, first.strokes[i].path);
    EXPECT_EQ(again.strokes[i].seed, first.strokes[i].seed);
  }
  // With the default growth a stroke cut short (here by the image's edge, within a pixel of
  // it) may reach carry_growth_px further each way, no more.
  const HatchOptions grow;
  const HatchPlacement grown = place_strokes(im.tone, im.dir, im.lines, grow, &first.strokes);
  EXPECT_EQ(grown.carry.kept, first.strokes.size());
  for (size_t i = 0; i < first.strokes.size(); ++i) {
    EXPECT_GE(grown.strokes[i].length, first.strokes[i].length);
    EXPECT_LE(grown.strokes[i].length, first.strokes[i].length + 2 * grow.carry_growth_px + 1e-9);
  }
}

}  // namespace
}  // namespace inkline

namespace inkline {
namespace {

// The honest tone error (strokes rasterized as drawn, both images blurred by the fixed
// Gaussian) on a uniform mid-grey plane, against 127 for no strokes at all. Measured 10.2 at
// 30° and 18.5 at 0° (the pixel-aligned case, where strokes on neighbouring rows of two greedy
// fronts meet out of phase and leave 1-row bands doubled or empty). Bounds: measured + ~35 %.
TEST(place_strokes, mid_grey_plane_matches_its_tone) {
  for (const auto& [angle, bound] : {std::pair{0.0f, 25.0}, std::pair{30.0f, 14.0}}) {
    Images im = make(200, 200, [](int, int) { return 128; }, [](int, int) { return true; }, angle);
    const HatchOptions opt;
    const HatchPlacement p = place_strokes(im.tone, im.dir, im.lines, opt);
    const Layer layer = final_strokes(p.strokes, im.lines, im.tone, opt);
    const ToneComparison c = compare_tone(layer.strokes, im.tone);
    std::printf("angle %.0f: %zu strokes, tone error %.2f\n", angle, p.strokes.size(), c.error);
    EXPECT_LT(c.error, bound) << "angle " << angle;
    // Ink conservation: the mean drawn darkness is near 127 (measured 108.8 at 0°, 125 at 30°).
    const std::vector<float> ink = ink_image(layer.strokes, 200, 200);
    double mean = 0;
    for (float v : ink) mean += v / ink.size();
    EXPECT_NEAR(mean, 127.0, 22.0) << "angle " << angle;
  }
}

TEST(tone_error, blur_and_ink_are_exact_on_simple_cases) {
  // A horizontal 1 px pen along a pixel row covers that row fully, nothing else.
  Stroke s;
  s.points = {{2.0, 5.5}, {18.0, 5.5}};
  s.width = 1.0;
  const std::vector<float> ink = ink_image({s}, 20, 10);
  EXPECT_NEAR(ink[5 * 20 + 10], 255.0f, 1e-3);
  EXPECT_NEAR(ink[4 * 20 + 10], 0.0f, 1e-3);
  // Two crossing strokes composite OVER: half coverage twice leaves a quarter white.
  Stroke a, b;
  a.points = {{0.0, 5.0}, {20.0, 5.0}};   // on a pixel boundary: half of rows 4 and 5
  b.points = {{10.0, 0.0}, {10.0, 10.0}};
  a.width = b.width = 1.0;
  const std::vector<float> x = ink_image({a, b}, 20, 10);
  EXPECT_NEAR(x[5 * 20 + 10], 255.0f * 0.75f, 1e-3);
  // The blur keeps a constant image constant (weights renormalized at the border).
  const std::vector<float> flat = gaussian_blur(std::vector<float>(200, 77.0f), 20, 10, 2.0);
  for (float v : flat) EXPECT_NEAR(v, 77.0f, 1e-3);
}

}  // namespace
}  // namespace inkline

namespace inkline {
namespace {

// A sequence's strokes carry the paper's tone value: a new one is born (age 0, half drawn at
// fade_frames 1) except in the first frame, and placement credits it with the ink it is drawn
// with, so a frame of newborn strokes places more of them than one drawn in full; with
// fading off, all are credited in full.
TEST(place_strokes, strokes_born_fading_are_credited_with_the_ink_they_draw) {
  Images im = make(120, 100, [](int, int) { return 150; }, [](int, int) { return true; }, 25.0f);
  const std::vector<HatchStroke> none;
  HatchOptions opt;
  const HatchPlacement first = place_strokes(im.tone, im.dir, im.lines, opt, &none, true);
  const HatchPlacement born = place_strokes(im.tone, im.dir, im.lines, opt, &none, false);
  ASSERT_GT(first.strokes.size(), 50u);
  for (const HatchStroke& s : first.strokes) {
    EXPECT_EQ(s.age, opt.fade_frames);
    EXPECT_EQ(s.frames_left, stroke_lifetime(s.seed, opt));
    EXPECT_EQ(s.fade, 1.0);
  }
  for (const HatchStroke& s : born.strokes) {
    EXPECT_EQ(s.age, 0);
    EXPECT_EQ(s.fade, 0.5);
  }
  EXPECT_GT(double(born.strokes.size()), 1.3 * double(first.strokes.size())) << "half the ink each: more strokes";
  // The drawn picture keeps the tone: placement's own error no worse than the first frame's.
  EXPECT_LT(born.tone_error, first.tone_error + 5.0);
  opt.fade = HatchFade::Off;
  const HatchPlacement off = place_strokes(im.tone, im.dir, im.lines, opt, &none, false);
  EXPECT_EQ(off.strokes.size(), first.strokes.size()) << "credited in full when nothing fades";
}

}  // namespace
}  // namespace inkline
