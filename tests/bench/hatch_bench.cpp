// Hatching of the triceratops at 640×480 (pen-and-ink paper Fig. 7a: 2176 strokes, 11.3 s on a
// 1 GHz PC), whole and by part, and against the density parameter:
//   build/release/tests/inkline_bench --benchmark_filter='hatch' --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Counters: strokes, tone_error (0–255, compare_tone: strokes as drawn vs tone, both blurred).
// "place" = placement + final strokes + tone_error. One core: prefix `taskset -c 0`.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "hatch/final_strokes.h"
#include "hatch/hatch_frame.h"
#include "hatch/tone_error.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "raster/scene_renderers.h"
#include "raster/silhouette_image.h"
#include "scene/scene.h"

using namespace inkline;

namespace {

struct HatchFixture {
  PreparedScene scene;
  std::unique_ptr<SceneRenderers> renderers;  // ID image and shading
  FrameResult lines;
};

// The fitted triceratops, framed automatically (as `inkline render triceratops.off`), 640×480.
HatchFixture* fixture() {
  static std::unique_ptr<HatchFixture> f;
  if (f) return f.get();
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(file)) return nullptr;
  Scene s;
  s.source = file;
  s.meshes.push_back(fitted_mesh(file));
  s.camera.width = 640;
  s.camera.height = 480;
  f = std::make_unique<HatchFixture>();
  f->scene = prepare_scene(s);
  FrameOptions with_hatching;
  with_hatching.hatch.enabled = true;
  f->renderers = std::make_unique<SceneRenderers>(f->scene.geometry, with_hatching);
  f->lines = render_frame(f->scene.geometry, f->scene.camera, FrameOptions{}, *f->renderers);
  return f.get();
}

// part: "all" (tone + direction + silhouette images + placement + final + tone_error), "images",
// "place" / "place_steps" (placement + final strokes + tone_error).
void hatch(benchmark::State& state, const std::string& part) {
  HatchFixture* f = fixture();
  if (!f) {
    state.SkipWithError("mesh missing: run samples/fetch-meshes.sh");
    return;
  }
  HatchOptions opt;
  if (part == "place_steps") opt.steps = int(state.range(0));
  else opt.density = double(state.range(0)) / 100.0;
  const Camera& cam = f->scene.camera;
  const std::vector<Stroke>& lines = f->lines.frame.strokes(LayerKind::Lines);
  const glm::dvec3 light = FrameOptions{}.light_dir;
  SceneRenderers& r = *f->renderers;
  const ToneImage tone = r.tone().render(cam, light);
  const DirectionImage dir = r.direction().render(cam);
  const SilhouetteImage sil = silhouette_image(lines, cam.width, cam.height);
  double strokes = 0, error = 0;
  for (auto _ : state) {
    if (part == "all") {
      HatchFrame h = hatch_frame(r, f->scene.geometry, cam, light, lines, opt);
      strokes = double(h.strokes.size());
      error = h.tone_error.value_or(0.0);
      benchmark::DoNotOptimize(h);
    } else if (part == "images") {
      benchmark::DoNotOptimize(r.tone().render(cam, light));
      benchmark::DoNotOptimize(r.direction().render(cam));
    } else {
      HatchPlacement p = place_strokes(tone, dir, sil, opt);
      strokes = double(p.strokes.size());
      const Layer layer = final_strokes(p.strokes, sil, tone, opt);
      error = compare_tone(layer.strokes, tone).error;  // honest measure, as hatch_frame
      benchmark::DoNotOptimize(layer);
    }
  }
  state.counters["strokes"] = strokes;
  state.counters["tone_error"] = error;
}

const bool registered = [] {
  benchmark::RegisterBenchmark("hatch/triceratops_640x480/all", [](benchmark::State& s) { hatch(s, "all"); })
      ->Arg(100)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("hatch/triceratops_640x480/images", [](benchmark::State& s) { hatch(s, "images"); })
      ->Arg(100)->Unit(benchmark::kMillisecond);
  // Placement + final strokes against the density (Arg = density × 100).
  benchmark::RegisterBenchmark("hatch/triceratops_640x480/place", [](benchmark::State& s) { hatch(s, "place"); })
      ->Arg(25)->Arg(50)->Arg(75)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);
  // The same against --hatch-steps (Arg = steps each way): more, shorter strokes, same tone.
  benchmark::RegisterBenchmark("hatch/triceratops_640x480/place_steps", [](benchmark::State& s) { hatch(s, "place_steps"); })
      ->Arg(3)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
