// Randomized silhouette detection (hybrid paper §2) against the brute force, on turntables of
// the sample scenes turning 2° a frame for 20 frames (docs/accuracy.md, "Randomized silhouette
// detection"):
//   build/release/tests/inkline_bench --benchmark_filter='^detect/'
//       --benchmark_repetitions=5 --benchmark_report_aggregates_only=true   (one line)
// Each iteration detects one of frames 2 … 20 in turn, from the silhouette edges the method
// itself found at the frame before (the chain is computed once, before timing). Counters:
// found_share, the found silhouette's image-space length ÷ the brute force's (the median and
// the least over the frames), and the edges tested (median). Registered from a static
// initializer (frame_bench.cpp owns main()).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/prepare_scene.h"
#include "pipeline/sequence.h"
#include "scene/load_scene.h"
#include "silhouette/detect_edges.h"

using namespace inkline;

namespace {

constexpr int kFrames = 20;

struct Turntable {
  PreparedScene prepared;
  std::vector<Camera> cameras;  // frames 1 … kFrames
};

// samples/NAME.xml turning 40° over frames 1-20 (2° a frame), cameras as the CLI makes them.
Turntable* turntable(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Turntable>> cache;
  auto& slot = cache[name];
  if (slot) return slot.get();
  const std::string dir = std::string(INKLINE_SOURCE_DIR) + "/samples/";
  if (!std::filesystem::exists(dir + "meshes/" + name + ".off")) return nullptr;
  Scene s = load_scene(dir + name + ".xml");
  s.animation.turntable_deg = 2.0 * kFrames;
  s.has_render_frames = true;
  s.render_frames = {1, kFrames};
  auto t = std::make_unique<Turntable>();
  t->prepared = prepare_scene(s);
  Sequence seq(s, t->prepared, FrameOptions{}, plan_sequence(s));
  for (int k = 1; k <= kFrames; ++k) t->cameras.push_back(seq.camera_at(k));
  slot = std::move(t);
  return slot.get();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void detect(benchmark::State& state, const std::string& mesh, double fraction) {
  Turntable* t = turntable(mesh);
  if (!t) {
    state.SkipWithError("mesh missing: run samples/fetch-meshes.sh");
    return;
  }
  const MeshGeometry& g = t->prepared.geometry;
  DetectOptions opt;
  opt.method = fraction < 0.0 ? DetectMethod::Brute : DetectMethod::Random;
  opt.random_fraction = std::max(fraction, 0.0);
  // The chain: what each frame starts from, as a sequence hands it on.
  std::vector<std::vector<uint32_t>> previous(kFrames + 1);
  std::vector<double> share, tested;
  for (int k = 1; k <= kFrames; ++k) {
    const Camera& cam = t->cameras[k - 1];
    const DetectedEdges d = detect_edges(g, cam, opt, previous[k - 1], detect_seed(k));
    previous[k] = d.silhouette_edges;
    if (k == 1) continue;
    const double all = image_length_px(g, cam, detect_edges(g, cam).silhouette_edges);
    share.push_back(all > 0.0 ? image_length_px(g, cam, d.silhouette_edges) / all : 1.0);
    tested.push_back(double(d.edges_tested));
  }
  int k = 2;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detect_edges(g, t->cameras[k - 1], opt, previous[k - 1], detect_seed(k)));
    k = k == kFrames ? 2 : k + 1;
  }
  state.counters["found_share"] = median(share);
  state.counters["found_share_min"] = *std::min_element(share.begin(), share.end());
  state.counters["edges_tested"] = median(tested);
  state.counters["edges"] = double(g.n_edges());
}

const bool registered = [] {
  for (const char* mesh : {"triceratops", "armadillo"}) {
    benchmark::RegisterBenchmark((std::string("detect/") + mesh + "/brute").c_str(),
                                 [=](benchmark::State& s) { detect(s, mesh, -1.0); })
        ->Unit(benchmark::kMicrosecond);
    for (double f : {0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.3})
      benchmark::RegisterBenchmark((std::string("detect/") + mesh + "/random/" + std::to_string(f).substr(0, 4)).c_str(),
                                   [=](benchmark::State& s) { detect(s, mesh, f); })
          ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace
