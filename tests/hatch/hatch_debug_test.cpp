// Writes the intermediate images of the triceratops hatching as PGM files, for looking at:
//   inkline_tests --gtest_also_run_disabled_tests --gtest_filter='hatch_debug.*'
// Disabled: it writes files to /tmp and asserts nothing. Options can be overridden for tuning
// with environment variables HATCH_<FIELD> (DENSITY, TOLERANCE, OVERDRAW, BLUR_BLACK, PEN,
// NEAR, STEPS, MIN_LENGTH, AMBIENT).
//   /tmp/hatch-tone.pgm      tone image
//   /tmp/hatch-tone-blur.pgm tone image blurred (kToneErrorBlurSigmaPx)
//   /tmp/hatch-ill-blur.pgm  final strokes rasterized and blurred the same way
//   /tmp/hatch-error.pgm     128 + (illustration − tone) of the two, ×1 (dark = too dark)
//   /tmp/hatch-diff.pgm      placement's difference image, 128 + D/2
//   /tmp/hatch-render.pgm    placement's render image (quadratic strokes)
//   /tmp/hatch-ink.pgm       final strokes rasterized (unblurred)
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "hatch/final_strokes.h"
#include "hatch/hatch_frame.h"
#include "hatch/tone_error.h"
#include "pipeline/prepare_scene.h"
#include "raster/silhouette_image.h"
#include "support/scenes.h"

namespace inkline {
namespace {

void write_pgm(const std::string& path, int w, int h, const std::vector<uint8_t>& v) {
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fprintf(f, "P5 %d %d 255\n", w, h);
  std::fwrite(v.data(), 1, v.size(), f);
  std::fclose(f);
}

template <class T>
void env(const char* name, T& v) {
  if (const char* s = std::getenv(name)) v = T(std::atof(s));
}

TEST(hatch_debug, DISABLED_dump_triceratops) {
  auto g = test::sample_geometry("triceratops");
  if (!g) GTEST_SKIP() << "mesh missing";
  Camera cam = frame_bounds(Camera{}, g->bbox_min, g->bbox_max);
  cam.width = 640, cam.height = 480;
  cam = with_scene_depth_range(cam, *g);
  FrameResult fr = test::render(*g, cam);
  HatchOptions opt;
  env("HATCH_DENSITY", opt.density);
  env("HATCH_TOLERANCE", opt.tolerance);
  env("HATCH_OVERDRAW", opt.overdraw);
  env("HATCH_BLUR_BLACK", opt.blur_black_px);
  env("HATCH_PEN", opt.pen_width_px);
  env("HATCH_NEAR", opt.near_fraction);
  env("HATCH_STEPS", opt.steps);
  env("HATCH_MIN_LENGTH", opt.min_length_px);
  env("HATCH_AMBIENT", opt.tone.ambient);
  const ShadedMesh mesh(*g, opt.tone.smooth_angle_deg);
  const ToneImage tone = ToneRenderer(mesh, opt.tone).render(cam, FrameOptions{}.light_dir);
  const DirectionImage dir = DirectionRenderer(mesh).render(cam);
  const SilhouetteImage sil = silhouette_image(fr.frame.strokes(LayerKind::Lines), cam.width, cam.height);
  HatchPlacement p = place_strokes(tone, dir, sil, opt);
  const Layer layer = final_strokes(p.strokes, sil, tone, opt);
  const ToneComparison c = compare_tone(layer.strokes, tone);
  const std::vector<float> ink = ink_image(layer.strokes, cam.width, cam.height);
  double mean_tone = 0, mean_ill = 0, n = 0, mean_d = 0, above = 0;
  for (size_t i = 0; i < c.tone.size(); ++i)
    if (tone.object[i]) {
      mean_tone += tone.tone[i], mean_ill += 255.0 - ink[i], ++n, mean_d += p.difference[i];
      above += p.difference[i] > opt.tolerance;
    }
  std::printf("mean difference %.1f, above tolerance %.0f of %.0f\n", mean_d / n, above, n);
  std::printf("strokes %zu rejected %zu model_error %.2f tone_error %.2f mean tone %.1f mean illustration %.1f\n",
              p.strokes.size(), p.rejected, p.tone_error, c.error, mean_tone / n, mean_ill / n);
  auto u8 = [](double v) { return uint8_t(std::clamp(v, 0.0, 255.0)); };
  const size_t N = c.tone.size();
  std::vector<uint8_t> d(N), tb(N), ib(N), e(N), k(N);
  for (size_t i = 0; i < N; ++i) {
    d[i] = u8(128.0 + p.difference[i] * 0.5);
    tb[i] = u8(c.tone[i]);
    ib[i] = u8(c.illustration[i]);
    e[i] = tone.object[i] ? u8(128.0 + c.illustration[i] - c.tone[i]) : 255;
    k[i] = u8(255.0 - ink[i]);
  }
  write_pgm("/tmp/hatch-tone.pgm", tone.width, tone.height, tone.tone);
  write_pgm("/tmp/hatch-tone-blur.pgm", tone.width, tone.height, tb);
  write_pgm("/tmp/hatch-ill-blur.pgm", tone.width, tone.height, ib);
  write_pgm("/tmp/hatch-error.pgm", tone.width, tone.height, e);
  write_pgm("/tmp/hatch-diff.pgm", tone.width, tone.height, d);
  write_pgm("/tmp/hatch-render.pgm", tone.width, tone.height, p.render);
  write_pgm("/tmp/hatch-ink.pgm", tone.width, tone.height, k);
}

// The same options on a uniform 200×200 plane of tone HATCH_TONE (default 128), at 0° and 30°.
TEST(hatch_debug, DISABLED_plane) {
  HatchOptions opt;
  env("HATCH_DENSITY", opt.density);
  env("HATCH_TOLERANCE", opt.tolerance);
  env("HATCH_OVERDRAW", opt.overdraw);
  env("HATCH_BLUR_BLACK", opt.blur_black_px);
  env("HATCH_NEAR", opt.near_fraction);
  int t = 128;
  env("HATCH_TONE", t);
  for (float angle : {0.0f, 30.0f}) {
    ToneImage tone;
    DirectionImage dir;
    SilhouetteImage sil;
    tone.width = dir.width = sil.width = tone.height = dir.height = sil.height = 200;
    tone.tone.assign(40000, uint8_t(t));
    tone.object.assign(40000, 1);
    dir.angle_deg.assign(40000, angle);
    sil.line.assign(40000, 0);
    const HatchPlacement p = place_strokes(tone, dir, sil, opt);
    const Layer layer = final_strokes(p.strokes, sil, tone, opt);
    std::printf("plane %d angle %.0f: strokes %zu tone_error %.2f\n", t, angle, p.strokes.size(),
                compare_tone(layer.strokes, tone).error);
  }
}

}  // namespace
}  // namespace inkline
