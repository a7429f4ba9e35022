// Plotter mode's steps on many random pieces (the inputs of tests/plot/plot_frame_test.cpp):
//   build/release/tests/inkline_bench --benchmark_filter='^plot/' --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Registered from a static initializer (frame_bench.cpp owns main()).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/random.h"
#include "plot/order_paths.h"
#include "plot/remove_overlaps.h"

using namespace inkline;

namespace {

std::vector<plot::Polyline> random_segments(uint64_t seed, size_t n, double size, double len) {
  SplitMix64 r(seed);
  std::vector<plot::Polyline> out;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 a(r.uniform01() * size, r.uniform01() * size);
    const double t = r.uniform01() * 6.283185307179586;
    out.push_back({a, a + len * glm::dvec2(std::cos(t), std::sin(t))});
  }
  return out;
}

void order_20000(benchmark::State& state) {
  const std::vector<plot::Polyline> paths = random_segments(99, 20000, 2000.0, 5.0);
  for (auto _ : state) benchmark::DoNotOptimize(plot::order_paths(paths, glm::dvec2(0.0)));
}

void overlaps_40000(benchmark::State& state) {
  std::vector<plot::Polyline> paths = random_segments(5, 20000, 1000.0, 1.0);
  const size_t n = paths.size();
  for (size_t i = 0; i < n; ++i) paths.push_back(paths[i]);
  for (int k = 0; k < 4; ++k) paths.push_back({{0.0, 250.0 * k}, {1e6, 250.0 * k + 3}});
  for (auto _ : state) benchmark::DoNotOptimize(plot::remove_overlaps(paths));
}

const bool registered = [] {
  benchmark::RegisterBenchmark("plot/order/20000_paths", order_20000)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("plot/overlaps/40004_paths", overlaps_40000)->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
