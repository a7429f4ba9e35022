// Per-stage timings of one frame on real meshes, at the foundation issue's camera:
//   build/release/tests/inkline_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Stages are timed separately (detect, ID image, visible segments) and as the whole frame;
// the ID image both with OpenGL (id_image) and with the CPU rasterizer (cpu_id_image), at
// 512² to 8192² (docs/performance.md, "ID images without OpenGL: the CPU rasterizer"):
//   build/release/tests/inkline_bench --benchmark_filter='id_image' --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "raster/cpu_id_rasterizer.h"
#include "raster/scene_renderers.h"
#include "scene/scene.h"
#include "silhouette/detect_edges.h"
#include "visibility/visible_segments.h"

using namespace inkline;

namespace {

struct Fixture {
  PreparedScene scene;
  std::unique_ptr<SceneRenderers> renderers;  // the ID rasterizer (OpenGL)
  std::unique_ptr<SceneRenderers> cpu;        // the CPU ID rasterizer, made when first asked for
  std::unique_ptr<SceneRenderers> cpu1;       // ... drawing on one thread
};

// The scene of the command: fitted mesh, eye (2.5,-2.5,1.8), z up, fov 35, 512².
Fixture* load(const std::string& name, int size) {
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/" + name + ".off";
  if (!std::filesystem::exists(file)) return nullptr;
  Scene s;
  s.source = file;
  s.meshes.push_back(fitted_mesh(file));
  s.camera_given = true;
  s.camera.width = s.camera.height = size;
  auto* f = new Fixture{prepare_scene(s), nullptr, nullptr, nullptr};
  RendererNeeds gl;
  gl.id_image = true;
  gl.id_raster = IdRaster::Gl;
  f->renderers = std::make_unique<SceneRenderers>(f->scene.geometry, gl);
  return f;
}

Fixture* cached(const std::string& name, int size) {
  static std::map<std::string, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[name + std::to_string(size)];
  if (!slot) slot.reset(load(name, size));
  return slot.get();
}

void frame(benchmark::State& state, const std::string& name, const std::string& stage) {
  Fixture* f = cached(name, int(state.range(0)));
  if (!f) {
    state.SkipWithError("mesh missing: run samples/fetch-meshes.sh");
    return;
  }
  const MeshGeometry& g = f->scene.geometry;
  const Camera& cam = f->scene.camera;
  const DetectedEdges detected = detect_edges(g, cam);
  const bool on_cpu = stage.rfind("cpu_", 0) == 0;
  const bool one_thread = stage == "cpu1_id_image";  // the CPU rasterizer on one thread
  if (on_cpu && !f->cpu) {
    RendererNeeds needs;
    needs.id_image = true;
    needs.id_raster = IdRaster::Cpu;
    f->cpu = std::make_unique<SceneRenderers>(g, needs);
  }
  if (one_thread && !f->cpu1) f->cpu1 = std::make_unique<SceneRenderers>(g, std::make_unique<CpuIdRasterizer>(g, 1), RendererNeeds{});
  SceneRenderers& renderers = one_thread ? *f->cpu1 : on_cpu ? *f->cpu : *f->renderers;
  IdRasterizer& ids = renderers.ids();
  FrameOptions opt;
  opt.visibility.id_raster = on_cpu ? IdRaster::Cpu : IdRaster::Gl;
  IdImage img;
  if (stage == "visibility") img = ids.render(cam, detected.features, 1.0);
  for (auto _ : state) {
    if (stage == "detect") {
      benchmark::DoNotOptimize(detect_edges(g, cam));
    } else if (stage == "id_image" || stage == "cpu_id_image" || one_thread) {
      benchmark::DoNotOptimize(ids.render(cam, detected.features, 1.0));
    } else if (stage == "visibility") {
      benchmark::DoNotOptimize(visible_segments(img, g, cam, detected.features));
    } else {  // the whole render_frame: detect, ID image, visible segments, linking, strokes
      benchmark::DoNotOptimize(render_frame(g, cam, opt, renderers));
    }
  }
}

void register_all() {
  for (const char* mesh : {"triceratops", "fandisk", "armadillo"})
    for (const char* stage : {"detect", "id_image", "cpu_id_image", "cpu1_id_image", "visibility", "frame", "cpu_frame"}) {
      auto* b = benchmark::RegisterBenchmark((std::string(mesh) + "/" + stage).c_str(),
                                             [=](benchmark::State& s) { frame(s, mesh, stage); });
      b->Arg(512)->Unit(benchmark::kMillisecond);
      const std::string st = stage;
      if (st.find("id_image") != std::string::npos || st == "visibility") b->Arg(2048)->Arg(4096)->Arg(8192);
    }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
