// Linking stage timings (overlap correction, parasites, CHECK-MATCH linking, parasite paths;
// all of them as "hybrid"; and the naive chaining)
// on real meshes at the foundation camera (fit, eye 2.5,-2.5,1.8, fov 35, 512²):
//   build/release/tests/inkline_bench --benchmark_filter='^link/' --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Registered from a static initializer (frame_bench.cpp owns main()).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "link/absorb_parasites.h"
#include "link/correct_overlaps.h"
#include "link/link_naive.h"
#include "link/link_segments.h"
#include "link/make_paths.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "raster/scene_renderers.h"
#include "scene/scene.h"
#include "silhouette/detect_edges.h"
#include "visibility/visible_segments.h"

using namespace inkline;

namespace {

struct LinkInput {
  PreparedScene scene;
  std::unique_ptr<SceneRenderers> renderers;  // the ID rasterizer
  DetectedEdges detected;
  IdImage img;
  std::vector<Segment> segments;
};

LinkInput* input(const std::string& name) {
  static std::map<std::string, std::unique_ptr<LinkInput>> cache;
  auto& slot = cache[name];
  if (slot) return slot.get();
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/" + name + ".off";
  if (!std::filesystem::exists(file)) return nullptr;
  Scene s;
  s.source = file;
  s.meshes.push_back(fitted_mesh(file));
  s.camera_given = true;  // the foundation camera: eye (2.5,-2.5,1.8) as given
  slot = std::make_unique<LinkInput>();
  slot->scene = prepare_scene(s);
  slot->renderers = std::make_unique<SceneRenderers>(slot->scene.geometry, FrameOptions{});
  const MeshGeometry& g = slot->scene.geometry;
  const Camera& cam = slot->scene.camera;
  slot->detected = detect_edges(g, cam);
  slot->img = slot->renderers->ids().render(cam, slot->detected.features, 1.0);
  slot->segments = visible_segments(slot->img, g, cam, slot->detected.features).segments;
  return slot.get();
}

void link_stage(benchmark::State& state, const std::string& name, const std::string& what) {
  LinkInput* in = input(name);
  if (!in) {
    state.SkipWithError("mesh missing: run samples/fetch-meshes.sh");
    return;
  }
  const MeshGeometry& g = in->scene.geometry;
  LinkOptions opt;
  // The inputs of each step, as make_paths hands them on.
  const std::vector<Segment> corrected = correct_overlaps(in->segments, opt).segments;
  const std::vector<Segment> kept = absorb_parasites(corrected, g.edge_mesh, opt.absorb_px).segments;
  const std::vector<Path> linked = link_segments(kept, g, &in->img, in->detected.features, opt);
  for (auto _ : state) {
    if (what == "correct") {
      benchmark::DoNotOptimize(correct_overlaps(in->segments, opt));
    } else if (what == "absorb") {
      benchmark::DoNotOptimize(absorb_parasites(corrected, g.edge_mesh, opt.absorb_px));
    } else if (what == "check_match") {
      benchmark::DoNotOptimize(link_segments(kept, g, &in->img, in->detected.features, opt));
    } else if (what == "absorb_paths") {
      std::vector<Path> paths = linked;
      benchmark::DoNotOptimize(absorb_parasite_paths(paths, opt.absorb_px));
    } else if (what == "naive") {
      benchmark::DoNotOptimize(link_naive(in->segments, g));
    } else {  // what render_frame times as ms.link: all of the above
      benchmark::DoNotOptimize(make_paths(in->segments, g, &in->img, in->detected.features, opt));
    }
  }
  state.counters["segments"] = double(in->segments.size());
}

const bool registered = [] {
  for (const char* mesh : {"triceratops", "fandisk", "armadillo"})
    for (const char* what : {"correct", "absorb", "check_match", "absorb_paths", "hybrid", "naive"})
      benchmark::RegisterBenchmark((std::string("link/") + mesh + "/" + what).c_str(),
                                   [=](benchmark::State& s) { link_stage(s, mesh, what); })
          ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
