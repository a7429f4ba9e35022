// A scene's renderers are made only when its frames need them, and asking for one that was
// not made is an internal error, not a silent fallback.
#include "raster/scene_renderers.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "pipeline/render_frame.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;

TEST(scene_renderers, made_only_when_needed) {
  const MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  FrameOptions exact;
  exact.visibility_mode = VisibilityMode::Exact;
  EXPECT_FALSE(renderer_needs(exact).id_image);
  EXPECT_FALSE(renderer_needs(exact).shading);
  SceneRenderers none(g, exact);
  EXPECT_FALSE(none.has_ids());
  EXPECT_FALSE(none.has_shading());
  EXPECT_THROW(none.ids(), InternalError);
  EXPECT_THROW(none.tone(), InternalError);
  EXPECT_THROW(none.direction(), InternalError);

  SceneRenderers lines(g, FrameOptions{});  // the default: ID image, no hatching
  EXPECT_TRUE(lines.has_ids());
  EXPECT_FALSE(lines.has_shading());

  FrameOptions hatched;
  hatched.hatch.enabled = true;
  hatched.visibility_mode = VisibilityMode::Exact;
  SceneRenderers shading(g, hatched);
  EXPECT_FALSE(shading.has_ids());
  EXPECT_TRUE(shading.has_shading());
  const Camera cam = test::look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 64, 64);
  EXPECT_EQ(shading.tone().render(cam, {0, 0, 1}).width, 64);
  EXPECT_EQ(shading.direction().render(cam).width, 64);
}

// Another ID rasterizer drops in behind the interface: the pipeline asks it for the image.
TEST(scene_renderers, take_another_id_rasterizer) {
  struct Blank final : IdRasterizer {
    int calls = 0;
    IdImage render(const Camera& cam, const std::vector<FeatureEdge>&, double) override {
      ++calls;
      IdImage img;
      img.width = cam.width, img.height = cam.height;
      img.ids.assign(size_t(cam.width) * size_t(cam.height), IdImage::kBackground);
      return img;
    }
    void move_to(const MeshGeometry&) override {}
  };
  const MeshGeometry g = test::geometry_of({{make_cube(1.0)}});
  auto blank = std::make_unique<Blank>();
  Blank* seen = blank.get();
  SceneRenderers r(g, std::move(blank), RendererNeeds{});
  const Camera cam = test::look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), 32, 32);
  const IdImage img = r.ids().render(cam, {}, 1.0);
  EXPECT_EQ(seen->calls, 1);
  EXPECT_EQ(img.width, 32);
  // The whole frame with it: nothing shows in a blank ID image, so no segment is visible.
  const FrameResult f = render_frame(g, cam, FrameOptions{}, r);
  EXPECT_EQ(seen->calls, 2);
  EXPECT_TRUE(f.segments.empty());
  EXPECT_EQ(f.stats.get_count("edges_in_L"), 0.0);
  EXPECT_GT(f.stats.get_count("silhouette_edges"), 0.0);
}
