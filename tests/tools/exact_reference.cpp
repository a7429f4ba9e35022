// exact-reference: how exactly an SVG inkline drew a bare mesh matches an independent exact
// reference of its visible feature lines (tests/support/reference_visibility), within several
// distances (docs/accuracy.md, "Drawn paths").
//   exact-reference MESH.off DRAWN.svg [--eye X,Y,Z] [--size WxH] [--lines LIST]
// The mesh is fitted and seen as `inkline render MESH --fit` sees it (target 0, up z, fov
// 35); give the same --eye, --size and --lines as the render.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "export/svg_diff.h"
#include "pipeline/prepare_scene.h"
#include "scene/build_geometry.h"
#include "scene/load_mesh.h"
#include "silhouette/detect_edges.h"
#include "support/reference_visibility.h"
#include "support/svg_paths.h"

using namespace inkline;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: exact-reference MESH.off DRAWN.svg [--eye X,Y,Z] [--size WxH] [--lines LIST]\n");
    return 2;
  }
  try {
    Camera cam;
    cam.width = cam.height = 512;
    DetectOptions det;
    det.kinds = EdgeKind::Silhouette | EdgeKind::Border | EdgeKind::Crease;
    for (int i = 3; i + 1 < argc; i += 2) {
      const std::string a = argv[i], v = argv[i + 1];
      if (a == "--eye") {
        if (std::sscanf(v.c_str(), "%lf,%lf,%lf", &cam.eye.x, &cam.eye.y, &cam.eye.z) != 3)
          throw std::runtime_error("--eye X,Y,Z");
      } else if (a == "--size") {
        if (std::sscanf(v.c_str(), "%dx%d", &cam.width, &cam.height) != 2) throw std::runtime_error("--size WxH");
      } else if (a == "--lines") {
        if (!parse_edge_kinds(v, det.kinds)) throw std::runtime_error("--lines: silhouette,border,crease or all");
      } else {
        throw std::runtime_error("unknown option " + a);
      }
    }
    LoadedMesh loaded = load_mesh(argv[1]);
    MeshGeometry g;
    append_geometry(g, loaded.mesh, fit_transform(loaded.mesh), 0);
    cam = with_scene_depth_range(cam, g);
    const test::ReferenceLines ref = test::reference_visibility(g, cam, detect_edges(g, cam, det).features);
    std::vector<std::vector<glm::dvec2>> drawn;
    const std::vector<test::SvgPath> paths = test::svg_paths(argv[2]);
    for (const test::SvgPath& p : paths)
      for (const auto& sub : p.subpaths) drawn.push_back(sub);
    std::printf("paths %zu, reference runs %zu (%zu rays, %zu edges behind the eye skipped)\n",
                paths.size(), ref.lines.size(), ref.samples, ref.edges_skipped);
    std::printf("tol_px\tprecision\trecall\tF1\n");
    for (double tol : {0.05, 0.25, 0.5, 1.0}) {
      const DiffResult d = diff_polylines(drawn, ref.lines, {tol});
      std::printf("%.2f\t%.5f\t%.5f\t%.5f\n", tol, d.precision, d.recall, d.f1);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "exact-reference: %s\n", e.what());
    return 2;
  }
}
