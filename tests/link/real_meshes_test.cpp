// Linking on real meshes at the foundation camera (fit, eye 2.5,-2.5,1.8, target 0, up z,
// fov 35, 512²), against the foundation's one-stroke-per-segment output and against
// --linking naive. The figures are recorded in docs/pipeline.md ("Linking").
#include <gtest/gtest.h>

#include <cstdio>

#include "link/link_checks.h"
#include "support/scenes.h"

using namespace inkline;
using namespace inkline::test;

namespace {

struct Expect {
  const char* mesh;
  double max_path_to_segments;  // [px]
};

}  // namespace

// The targets: >= 5x fewer paths than segments, >= 5x fewer zig-zags than naive,
// coverage within 1 px both ways. Measured (docs/pipeline.md): 5.02x / 21x on triceratops,
// 25x / (0 vs 9) on fandisk, 6.75x / 11x on armadillo; coverage <= 0.99 px, except on
// fandisk paths -> segments 1.31 px: a path following its mesh edges through a vertex that
// the visible runs of both edges stop 1.3 px short of (tol::kLinkVertexSlackPx). The
// linking as the paper has it, across kinds (--join-kinds; apart, the triceratops has 89
// paths instead of 84, 4.7x).
TEST(link_real_meshes, fewer_paths_fewer_zigzags_same_outline) {
  for (const Expect& e : {Expect{"triceratops", 1.0}, Expect{"fandisk", 1.35}, Expect{"armadillo", 1.0}}) {
    auto g = sample_geometry(e.mesh);
    if (!g) GTEST_SKIP() << "samples/meshes missing: run samples/fetch-meshes.sh";
    SCOPED_TRACE(e.mesh);
    const Camera cam = foundation_camera(*g);
    FrameOptions hybrid_opt;
    hybrid_opt.link.join_kinds = true;
    const FrameResult hybrid = render(*g, cam, hybrid_opt);
    FrameOptions naive_opt = hybrid_opt;
    naive_opt.link.mode = LinkMode::Naive;
    const FrameResult naive = render(*g, cam, naive_opt);
    const double segs = hybrid.stats.get_count("segments");
    const double paths = hybrid.stats.get_count("paths");
    const double zig = hybrid.stats.get_count("zigzags"), zig_naive = naive.stats.get_count("zigzags");
    const double cover_seg = max_distance(hybrid.segments, hybrid.paths);
    const double cover_path = max_distance(hybrid.paths, hybrid.segments);
    std::printf("%s: segments %.0f paths %.0f (naive %.0f) closed %.0f zigzags %.0f (naive %.0f) "
                "merged %.0f eliminated %.0f median %.1f max %.1f px; segments->paths %.3f px, "
                "paths->segments %.3f px\n",
                e.mesh, segs, paths, naive.stats.get_count("paths"),
                hybrid.stats.get_count("closed_paths"), zig, zig_naive,
                hybrid.stats.get_count("segments_merged"), hybrid.stats.get_count("segments_eliminated"),
                hybrid.stats.get_count("path_length_px.median"), hybrid.stats.get_count("path_length_px.max"),
                cover_seg, cover_path);
    EXPECT_GE(segs / paths, 5.0);
    EXPECT_GE(zig_naive, 5.0 * zig);
    EXPECT_LT(zig, zig_naive);
    EXPECT_LE(cover_seg, 1.0);
    EXPECT_LE(cover_path, e.max_path_to_segments);
    EXPECT_EQ(naive.segments.size(), hybrid.segments.size());  // same input to both modes
  }
}
