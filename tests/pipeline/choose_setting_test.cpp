#include "pipeline/choose_setting.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "export/svg_diff.h"
#include "raster/gl_context.h"
#include "support/scenes.h"

using namespace inkline;
using namespace inkline::test;

namespace {

double chosen_cost(const SettingChoice& c) {
  for (const SettingProbe& p : c.probes)
    if ((c.mode == VisibilityMode::Exact && p.id_scale == 0.0) ||
        (c.mode == VisibilityMode::IdImage && p.id_scale == c.id_scale))
      return p.cost_estimate_ms;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

// On each sample mesh: the setting chosen for PX draws paths with at least 99 % of their
// length within PX of the exact mode's, and of the exact mode's within PX of them; a larger PX
// never chooses a dearer setting; below 0.1 px the choice is the exact mode.
TEST(choose_setting, chosen_setting_meets_the_request_and_less_accuracy_is_never_dearer) {
  for (const char* mesh : {"triceratops", "fandisk", "armadillo", "elephant"}) {
    auto g = sample_geometry(mesh);
    if (!g) GTEST_SKIP() << "samples/meshes missing: run samples/fetch-meshes.sh";
    SCOPED_TRACE(mesh);
    const Camera cam = foundation_camera(*g);
    FrameOptions exact_opt;
    exact_opt.visibility_mode = VisibilityMode::Exact;
    const auto exact = path_polylines(render(*g, cam, exact_opt).paths);
    RendererNeeds needs;
    needs.id_image = true;
    SceneRenderers renderers(*g, needs);
    double last_cost = std::numeric_limits<double>::infinity();
    for (double px : {0.05, 0.25, 0.5, 1.0, 2.0}) {
      SCOPED_TRACE(px);
      const SettingChoice c = choose_setting(*g, cam, FrameOptions{}, px, renderers, shared_gl_context().max_size());
      if (px < 0.1) {
        EXPECT_EQ(c.mode, VisibilityMode::Exact);
      }
      FrameOptions opt;
      opt.visibility_mode = c.mode;
      opt.id_scale = c.id_scale;
      const auto drawn = path_polylines(render(*g, cam, opt).paths);
      const DiffResult d = diff_polylines(drawn, exact, {px});
      std::printf("%s %.2f px: %s -> precision %.4f recall %.4f\n", mesh, px, c.reason.c_str(), d.precision, d.recall);
      EXPECT_GE(d.precision, 0.99);
      EXPECT_GE(d.recall, 0.99);
      const double cost = chosen_cost(c);
      if (px >= 0.1) {
        EXPECT_GT(cost, 0.0);
        EXPECT_LE(cost, last_cost);
        last_cost = cost;
      }
    }
  }
}

// The same scene and request give the same choice (no timing enters it).
TEST(choose_setting, deterministic) {
  auto g = sample_geometry("triceratops");
  if (!g) GTEST_SKIP() << "samples/meshes missing: run samples/fetch-meshes.sh";
  const Camera cam = foundation_camera(*g);
  RendererNeeds needs;
  needs.id_image = true;
  SceneRenderers renderers(*g, needs);
  const int side = shared_gl_context().max_size();
  const SettingChoice a = choose_setting(*g, cam, FrameOptions{}, 0.5, renderers, side);
  const SettingChoice b = choose_setting(*g, cam, FrameOptions{}, 0.5, renderers, side);
  EXPECT_EQ(a.reason, b.reason);
  ASSERT_EQ(a.probes.size(), b.probes.size());
  for (size_t i = 0; i < a.probes.size(); ++i) {
    EXPECT_EQ(a.probes[i].precision, b.probes[i].precision);
    EXPECT_EQ(a.probes[i].recall, b.probes[i].recall);
  }
}
