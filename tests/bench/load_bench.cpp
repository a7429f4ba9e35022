// Loading large meshes (docs/performance.md, "Loading large meshes"): a generated closed mesh
// of 5 k, 50 k, 500 k, 1 M and 4 M triangles, as text OFF, binary PLY and binary STL,
// read (read_mesh_file), loaded (load_mesh_soup: validation and edges) and appended to the
// frame's MeshGeometry (append_geometry: normals, edges, edge index). The meshes come from
// the make-mesh tool:
//   mkdir -p build/meshes && for n in 5000 50000 500000 1000000 4000000; do
//     build/release/tests/make-mesh $n build/meshes/m$n; done
//   build/release/tests/inkline_bench --benchmark_filter='^load/'
// A missing file skips its benchmark. Counters: triangles, and bytes of the file per second.
// Registered from a static initializer (frame_bench.cpp owns main()).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "scene/build_geometry.h"
#include "scene/load_mesh.h"
#include "scene/read_mesh_file.h"

using namespace inkline;

namespace {

std::string mesh_path(long n, const char* ext) {
  return std::string(INKLINE_SOURCE_DIR) + "/build/meshes/m" + std::to_string(n) + "." + ext;
}

enum class Step { read, load, geometry };

void run(benchmark::State& state, Step step, const char* ext) {
  const std::string path = mesh_path(long(state.range(0)), ext);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError((path + " is missing: run make-mesh (see load_bench.cpp)").c_str());
    return;
  }
  size_t faces = 0;
  for (auto _ : state) {
    if (step == Step::read) {
      const MeshFile f = read_mesh_file(path);
      faces = f.n_polygons();
      benchmark::DoNotOptimize(f.corners.data());
      continue;
    }
    LoadedSoup s = load_mesh_soup(path);
    faces = s.soup.n_faces();
    if (step == Step::load) {
      benchmark::DoNotOptimize(s.soup.edges.data());
      continue;
    }
    MeshGeometry g;
    const glm::dmat4 fit = fit_transform(s.soup);
    append_geometry(g, std::move(s.soup), fit, 0);  // as prepare_scene hands it over
    benchmark::DoNotOptimize(g.edge_index.by_sharpness.data());
  }
  state.counters["triangles"] = double(faces);
  state.SetBytesProcessed(int64_t(state.iterations()) *
                          int64_t(std::filesystem::file_size(path)));
}

void register_all() {
  const struct { const char* name; Step step; } steps[] = {
      {"read", Step::read}, {"load", Step::load}, {"geometry", Step::geometry}};
  for (const char* ext : {"off", "ply", "stl"})
    for (const auto& s : steps) {
      const std::string name = std::string("load/") + s.name + "/" + ext;
      auto* b = benchmark::RegisterBenchmark(
          name.c_str(), [step = s.step, ext](benchmark::State& st) { run(st, step, ext); });
      b->Arg(5000)->Arg(50000)->Arg(500000)->Arg(1000000)->Arg(4000000);
      b->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
    }
}

const bool registered = (register_all(), true);

}  // namespace
