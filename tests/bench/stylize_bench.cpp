// Cost of the stylize stage (hybrid §6) against the whole frame, triceratops at 512²:
//   build/release/tests/inkline_bench --benchmark_filter='^stylize/' --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// stylize/triceratops/PRESET: stylize_paths() (+ the per-mesh cues) on the frame's linked
// paths; stylize/triceratops/frame/PRESET: the whole render_frame() with that style
// (frame/plain: no style). "+clean" adds --clean-outlines.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "raster/scene_renderers.h"
#include "scene/scene.h"
#include "stylize/stylize_paths.h"

using namespace inkline;

namespace {

struct StylizeFixture {
  PreparedScene scene;
  std::unique_ptr<SceneRenderers> renderers;  // the ID rasterizer
  std::vector<Path> paths;
};

StylizeFixture* triceratops() {
  static std::unique_ptr<StylizeFixture> f;
  static bool tried = false;
  if (tried) return f.get();
  tried = true;
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(file)) return nullptr;
  Scene s;
  s.source = file;
  s.meshes.push_back(fitted_mesh(file));
  s.camera_given = true;
  s.camera.width = s.camera.height = 512;
  f = std::make_unique<StylizeFixture>();
  f->scene = prepare_scene(s);
  f->renderers = std::make_unique<SceneRenderers>(f->scene.geometry, FrameOptions{});
  f->paths = render_frame(f->scene.geometry, f->scene.camera, FrameOptions{}, *f->renderers).paths;
  return f.get();
}

StyleOptions options_for(const std::string& preset, bool clean) {
  StyleOptions o;
  if (preset == "plain") return o;
  o.enabled = true;
  o.styles = style_preset(preset);
  o.clean_outlines = clean;
  return o;
}

void stylize_only(benchmark::State& state, std::string preset, bool clean) {
  StylizeFixture* f = triceratops();
  if (!f) return state.SkipWithError("mesh missing: run samples/fetch-meshes.sh");
  const StyleOptions o = options_for(preset, clean);
  size_t strokes = 0;
  for (auto _ : state) {
    const StyleFrame cues = style_frame(f->scene.geometry, f->scene.camera);
    const std::vector<Stroke> s = stylize_paths(f->paths, cues, cues, o);
    strokes = s.size();
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["paths"] = double(f->paths.size());
  state.counters["strokes"] = double(strokes);
}

void whole_frame(benchmark::State& state, std::string preset, bool clean) {
  StylizeFixture* f = triceratops();
  if (!f) return state.SkipWithError("mesh missing: run samples/fetch-meshes.sh");
  FrameOptions opt;
  opt.style = options_for(preset, clean);
  for (auto _ : state)
    benchmark::DoNotOptimize(render_frame(f->scene.geometry, f->scene.camera, opt, *f->renderers));
}

const bool registered = [] {
  for (const std::string preset : {"plain", "ink", "brush", "sketchy", "technical"})
    for (bool clean : {false, true}) {
      if (clean && (preset != "ink" && preset != "brush")) continue;
      const std::string name = preset + (clean ? "+clean" : "");
      if (preset != "plain")
        benchmark::RegisterBenchmark(("stylize/triceratops/" + name).c_str(), stylize_only, preset, clean)
            ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("stylize/triceratops/frame/" + name).c_str(), whole_frame, preset, clean)
          ->Unit(benchmark::kMillisecond);
    }
  return true;
}();

}  // namespace
