// run_frames: a sequence's frames in order, drawn ahead on two threads or in turn on one.
#include "pipeline/run_frames.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include "scene/procedural_mesh.h"

using namespace inkline;

// Drawn ahead, the frames are handed on in order, on the calling thread, and are those of one
// thread: the dashes' phases and the hatch strokes each frame hands the next are the same.
TEST(run_frames, drawn_ahead_hands_on_the_frames_of_one_thread_in_order) {
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  Scene s;
  s.source = file;
  s.meshes.push_back(fitted_mesh(file));
  s.camera.width = 256;
  s.camera.height = 192;
  s.animation.turntable_deg = 10;
  s.has_render_frames = true;
  s.render_frames = {1, 5};
  const PreparedScene prepared = prepare_scene(s);
  FrameOptions opt;
  opt.hatch.enabled = true;
  opt.style.enabled = true;
  opt.style.styles = style_preset("dashed");
  SceneRenderers renderers(prepared.geometry, opt);
  const std::vector<int> frames = {1, 2, 3, 4, 5};
  auto run = [&](bool ahead) {
    Sequence seq(s, prepared, opt, plan_sequence(s));
    std::vector<FrameResult> out;
    const std::thread::id caller = std::this_thread::get_id();
    run_frames(seq, renderers, frames, ahead, [&](size_t i, const FrameResult& r, double ms) {
      EXPECT_EQ(i, out.size());
      EXPECT_EQ(r.frame.number, frames[i]);
      EXPECT_EQ(std::this_thread::get_id(), caller);
      EXPECT_GT(ms, 0.0);
      out.push_back(r);
    });
    return out;
  };
  const std::vector<FrameResult> one = run(false), two = run(true);
  ASSERT_EQ(two.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(one[i].state.hatch.size(), two[i].state.hatch.size()) << i;
    for (size_t j = 0; j < one[i].state.hatch.size(); ++j) EXPECT_EQ(one[i].state.hatch[j].path, two[i].state.hatch[j].path);
    const std::vector<Particle>& p = one[i].state.particles.particles;
    const std::vector<Particle>& q = two[i].state.particles.particles;
    ASSERT_EQ(p.size(), q.size()) << i;
    for (size_t j = 0; j < p.size(); ++j) EXPECT_EQ(p[j].phase, q[j].phase) << i << " " << j;
    // The phases carried to the next frame: the paths' (held centres, particles/centre_phase.h).
    const std::vector<Path>& a = one[i].state.particles.paths;
    const std::vector<Path>& b = two[i].state.particles.paths;
    ASSERT_EQ(a.size(), b.size()) << i;
    for (size_t j = 0; j < a.size(); ++j) EXPECT_EQ(a[j].phase, b[j].phase) << i << " " << j;
  }
  EXPECT_GT(one.back().state.hatch.size(), 20u);
  EXPECT_GT(one.back().state.particles.paths.size(), 10u);
}
