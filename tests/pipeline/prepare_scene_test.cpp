// The automatic camera of a still frames the projected outline with a 5 % margin.
#include "pipeline/prepare_scene.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace inkline;

TEST(prepare_scene, a_bare_mesh_fills_the_image_but_for_the_margin) {
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  for (const auto& [w, h] : {std::pair{512, 512}, std::pair{640, 360}, std::pair{300, 600}}) {
    Scene s;
    s.source = file;
    s.meshes.push_back(fitted_mesh(file));
    s.camera.width = w, s.camera.height = h;
    const PreparedScene p = prepare_scene(s);
    const glm::dmat4 vp = p.camera.view_projection();
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (const glm::dvec3& v : p.geometry.positions) {
      const glm::dvec3 q = project_to_image(vp, v, w, h);
      lo = glm::min(lo, glm::dvec2(q)), hi = glm::max(hi, glm::dvec2(q));
    }
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    // The narrower way fits: that extent is 90 % of the image, the other at most 90 %.
    const double fx = (hi.x - lo.x) / w, fy = (hi.y - lo.y) / h;
    EXPECT_NEAR(std::max(fx, fy), 1.0 - 2.0 * kAutoFrameMargin, 2e-3);
    EXPECT_LE(std::min(fx, fy), 1.0 - 2.0 * kAutoFrameMargin + 2e-3);
    EXPECT_NEAR((lo.x + hi.x) / 2, w / 2.0, 0.005 * w);  // centred
    EXPECT_NEAR((lo.y + hi.y) / 2, h / 2.0, 0.005 * h);
  }
}
