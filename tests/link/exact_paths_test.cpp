// The exact mode's drawn paths (the SVG a user gets) against an independent exact reference
// (tests/support/reference_visibility): as exact as the visibility that found them. The views
// besides the triceratops one are not used by any other test. Figures: docs/accuracy.md,
// "Drawn paths".
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "export/svg_diff.h"
#include "silhouette/detect_edges.h"
#include "support/cli.h"
#include "support/reference_visibility.h"
#include "support/scenes.h"
#include "support/svg_paths.h"

using namespace inkline;
using namespace inkline::test;

namespace {

struct View {
  const char* mesh;
  glm::dvec3 eye;
  int width, height;
  EdgeKind kinds;
  const char* lines;
};

std::string eye_arg(glm::dvec3 e) {
  char b[96];
  std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g", e.x, e.y, e.z);
  return b;
}

// Every subpath of the file's paths, as polylines.
std::vector<std::vector<glm::dvec2>> drawn_lines(const std::string& svg, size_t& paths) {
  std::vector<std::vector<glm::dvec2>> out;
  const std::vector<SvgPath> all = svg_paths(svg);
  paths = all.size();
  for (const SvgPath& p : all)
    for (const auto& sub : p.subpaths) out.push_back(sub);
  return out;
}

}  // namespace

// The view and four more: F1 >= 0.999 within 0.05 px of the reference, and on the
// triceratops no more paths than Blender's Freestyle draws there (94 chains).
TEST(exact_paths, drawn_paths_match_an_independent_reference_within_0_05_px) {
  const EdgeKind sb = EdgeKind::Silhouette | EdgeKind::Border;
  const View views[] = {
      {"triceratops", {2.5, -2.5, 1.8}, 512, 512, sb, "silhouette,border"},
      {"cow", {-1.5, -2.8, 0.9}, 640, 480, sb, "silhouette,border"},
      {"bunny00", {0.4, 2.9, 1.1}, 512, 512, sb, "silhouette,border"},
      {"mech-holes-shark", {2.2, 1.4, -1.9}, 600, 600, EdgeKind::All, "all"},
      {"ChineseDragon-10kv", {-2.6, 1.2, 1.9}, 800, 600, sb, "silhouette,border"},
  };
  const std::string dir = fresh_dir("exact_paths");
  for (const View& v : views) {
    SCOPED_TRACE(v.mesh);
    auto g = sample_geometry(v.mesh);
    if (!g) GTEST_SKIP() << "samples/meshes missing: run samples/fetch-meshes.sh";
    const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/" + v.mesh + ".off";
    const std::string svg = dir + "/" + v.mesh + ".svg";
    const CommandRun run = run_inkline(
        "render " + file + " --fit --eye " + eye_arg(v.eye) + " --size " + std::to_string(v.width) + "x" +
            std::to_string(v.height) + " --lines " + v.lines + " --visibility exact -o " + svg,
        dir);
    ASSERT_EQ(run.code, 0) << run.output;

    const Camera cam = look_at(*g, v.eye, glm::dvec3(0.0), v.width, v.height, 35.0);
    DetectOptions det;
    det.kinds = v.kinds;
    const ReferenceLines ref = reference_visibility(*g, cam, detect_edges(*g, cam, det).features);
    ASSERT_EQ(ref.edges_skipped, 0u);
    ASSERT_FALSE(ref.lines.empty());
    size_t paths = 0;
    const auto drawn = drawn_lines(svg, paths);
    const DiffResult d05 = diff_polylines(drawn, ref.lines, {0.05});
    const DiffResult d25 = diff_polylines(drawn, ref.lines, {0.25});
    std::printf("%s: paths %zu, reference runs %zu (%zu rays); within 0.05 px P %.5f R %.5f F1 %.5f; "
                "within 0.25 px F1 %.5f\n",
                v.mesh, paths, ref.lines.size(), ref.samples, d05.precision, d05.recall, d05.f1, d25.f1);
    EXPECT_GE(d05.f1, 0.999);
    if (std::string(v.mesh) == "triceratops") {
      EXPECT_LE(paths, 94u);
    }
  }
}

// Print resolution without pixels: a 512² and a 4096² exact render of one view are the same
// drawing scaled ×8 (inkline diff --scale-b 0.125 within 0.01 px at 512²), with the same paths.
TEST(exact_paths, output_size_only_scales_the_drawing) {
  const std::string dir = fresh_dir("exact_scale");
  for (const char* mesh : {"triceratops", "fandisk"}) {
    SCOPED_TRACE(mesh);
    const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/" + mesh + ".off";
    if (!sample_geometry(mesh)) GTEST_SKIP() << "samples/meshes missing: run samples/fetch-meshes.sh";
    for (int size : {512, 4096}) {
      const std::string n = std::to_string(size);
      const CommandRun r = run_inkline("render " + file + " --visibility exact --size " + n + "x" + n +
                                           " -q -o " + n + ".svg --stats " + n + ".json",
                                       dir);
      ASSERT_EQ(r.code, 0) << r.output;
    }
    const CommandRun d = run_inkline("diff 512.svg 4096.svg --scale-b 0.125 --tol 0.01 --min 1 --json", dir);
    EXPECT_EQ(d.code, 0) << d.output;
    auto paths = [&](const std::string& json) {
      const std::string s = slurp(dir + "/" + json);
      const size_t at = s.find("\"paths\": ");
      return at == std::string::npos ? -1 : std::atoi(s.c_str() + at + 9);
    };
    EXPECT_GT(paths("512.json"), 0);
    EXPECT_EQ(paths("512.json"), paths("4096.json"));
  }
}
