// Hatching that moves with the model (issue "Hatching that moves with the model", pen-and-ink
// §4): the carried share of hatch strokes measured on the SVG files inkline wrote
// (tests/support/hatch_carry.h), with coherence on and off; the tone error against placing
// every frame anew; a zoom; a turning light; --resume; the stats.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <regex>

#include "core/tolerances.h"
#include "support/cli.h"
#include "support/hatch_carry.h"
#include "support/scenes.h"

namespace fs = std::filesystem;
using namespace inkline;
using test::run_inkline;

namespace {

const std::string kTriceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";
// The issue's turntable: the foundation camera at 640×480, 2° a frame.
const std::string kCamera = " --fit --eye 2.5,-2.5,1.8 --up 0,0,1 --fov 35 --size 640x480 --hatch";

// The carried share of each frame pair of frames 1..n written as dir/prefix####.svg.
std::vector<double> carried(const std::string& dir, const std::string& prefix, int n) {
  std::vector<double> out;
  std::vector<test::StrokeEnds> before = test::hatch_stroke_ends(test::frame_file(dir, prefix, 1));
  for (int k = 2; k <= n; ++k) {
    const std::vector<test::StrokeEnds> next = test::hatch_stroke_ends(test::frame_file(dir, prefix, k));
    EXPECT_FALSE(next.empty()) << "frame " << k;
    out.push_back(test::carried_share(before, next, tol::kHatchCarriedMeasurePx));
    before = next;
  }
  return out;
}

// Every value of a count in a --stats file, frame by frame (name: a regex; a nested key as
// R"(outer": \{"inner)").
std::vector<double> counts(const std::string& stats_file, const std::string& name) {
  const std::string text = test::slurp(stats_file);
  const std::regex re("\"" + name + "\": ([0-9.e+-]+)");
  std::vector<double> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod((*it)[1]));
  return out;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

// Renders the same frames with coherence on and off into dir (on-####.svg, off-####.svg,
// on.json, off.json).
void render_both(const std::string& args, const std::string& dir) {
  for (const char* mode : {"on", "off"}) {
    const auto r = run_inkline(args + " --coherence " + mode + " -o " + mode + "-####.svg --stats " + mode + ".json", dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
}

}  // namespace

TEST(hatch_carry, carried_share_needs_both_ends_near_either_way_round) {
  const std::vector<test::StrokeEnds> before = {{{0, 0}, {10, 0}}, {{0, 20}, {10, 20}}};
  EXPECT_DOUBLE_EQ(test::carried_share(before, {{{0.5, 0.5}, {10, 1}}}, 1.5), 1.0);
  EXPECT_DOUBLE_EQ(test::carried_share(before, {{{10, 20.5}, {0, 21}}}, 1.5), 1.0);  // reversed
  EXPECT_DOUBLE_EQ(test::carried_share(before, {{{0, 0}, {12, 0}}}, 1.5), 0.0);     // one end off
  EXPECT_DOUBLE_EQ(test::carried_share(before, {{{0, 0}, {10, 20}}}, 1.5), 0.0);    // ends of two strokes
  EXPECT_DOUBLE_EQ(test::carried_share(before, {{{0, 0}, {10, 0}}, {{50, 50}, {60, 50}}}, 1.5), 0.5);
  EXPECT_DOUBLE_EQ(test::carried_share(before, {}, 1.5), 0.0);
}

TEST(hatch_coherence, the_triceratops_turntable_redraws_its_strokes) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("hatch-coherence-triceratops");
  render_both("render " + kTriceratops + kCamera + " --frames 1-20 --turntable 40", dir);
  const std::vector<double> on = carried(dir, "on-", 20), off = carried(dir, "off-", 20);
  // Measured (docs/accuracy.md, "Hatching across frames"): 0.735 on (median 0.76), 0.29 off.
  EXPECT_GE(mean(on), 0.65);
  EXPECT_GE(mean(on), 2.0 * mean(off));
  // The pre-roll: without it the first pairs carry less (measured 0.40 against 0.53 at the
  // first, 0.49 against 0.56 at the second).
  ASSERT_EQ(run_inkline("render " + kTriceratops + kCamera + " --timeline 1-20 --turntable 40 --hatch-preroll 0 "
                        "--frames 1-3 -o bare-####.svg",
                        dir)
                .code,
            0);
  const std::vector<double> bare = carried(dir, "bare-", 3);
  EXPECT_GT(on[0], bare[0] + 0.05);
  EXPECT_GT(on[1], bare[1] + 0.03);
  // The tone stays that of placing each frame anew (within 10 % on average, 20 % every frame).
  const std::vector<double> tone_on = counts(dir + "/on.json", "tone_error"),
                            tone_off = counts(dir + "/off.json", "tone_error");
  ASSERT_EQ(tone_on.size(), 20u);
  ASSERT_EQ(tone_off.size(), 20u);
  EXPECT_LE(mean(tone_on), 1.1 * mean(tone_off));
  for (size_t k = 0; k < 20; ++k) EXPECT_LE(tone_on[k], 1.2 * tone_off[k]) << "frame " << k + 1;
  // The stats say what became of the strokes: carried, new, dropped and why.
  const std::vector<double> kept = counts(dir + "/on.json", "carried"), fresh = counts(dir + "/on.json", "new");
  ASSERT_EQ(kept.size(), 20u);
  // Frame 1 too carries most of its strokes: from the pre-roll's frames before it.
  for (size_t k = 0; k < 20; ++k) EXPECT_GT(kept[k], fresh[k]) << "frame " << k + 1;
  for (const char* why : {"off_surface", "hidden", "lifetime", "crowded", "overdraw", "length"})
    EXPECT_EQ(counts(dir + "/on.json", why).size(), 20u) << why;
  EXPECT_TRUE(counts(dir + "/off.json", "carried").empty());  // nothing carried, nothing said
  // How far the surface moved the strokes bounds the measure (docs/accuracy.md, "Where the
  // 1.5 px measure stops"): a stroke whose centre the body swept 1.5 px or more counts as not
  // carried however it was redrawn. The body sweeps about 1.3 px a frame at first (2° a frame,
  // about 40 px from the axis) and the bound rises from 0.58 to 0.81 as it slows; the measure
  // follows it (measured: 0.01–0.08 below it in frames 2–10, 0.01–0.03 above from frame 11).
  const std::vector<double> moved = counts(dir + "/on.json", R"(moved_px": \{"median)"),
                            within = counts(dir + "/on.json", "moved_within_measure"),
                            bound = counts(dir + "/on.json", "carried_share_bound");
  ASSERT_EQ(moved.size(), 20u);
  ASSERT_EQ(within.size(), 20u);
  ASSERT_EQ(bound.size(), 20u);
  EXPECT_LT(within[1], 0.8);   // frame 2: measured 0.725 of the list moved less than 1.5 px
  EXPECT_GT(within[19], 0.9);  // frame 20: 0.951
  EXPECT_GT(moved[1], 1.0);
  EXPECT_LT(moved[1], 2.0);
  EXPECT_LT(moved[19], moved[1]);
  for (size_t k = 1; k < 20; ++k) {
    EXPECT_LE(on[k - 1], bound[k] + 0.05) << "frame " << k + 1;
    EXPECT_GE(on[k - 1], bound[k] - 0.1) << "frame " << k + 1;
  }
}

TEST(hatch_coherence, a_zoom_adds_strokes_as_the_model_grows_and_keeps_the_tone) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("hatch-coherence-zoom");
  render_both("render " + kTriceratops + kCamera + " --frames 1-12 --zoom 1.6", dir);
  const std::vector<double> strokes = counts(dir + "/on.json", "hatch_strokes");
  ASSERT_EQ(strokes.size(), 12u);
  EXPECT_GT(strokes.back(), 1.4 * strokes.front());  // the projected area grows 2.6×
  const std::vector<double> tone_on = counts(dir + "/on.json", "tone_error"),
                            tone_off = counts(dir + "/off.json", "tone_error");
  EXPECT_LE(mean(tone_on), 1.1 * mean(tone_off));
  EXPECT_GE(mean(carried(dir, "on-", 12)), 2.0 * mean(carried(dir, "off-", 12)));
}

TEST(hatch_coherence, a_turning_light_moves_the_tone_not_the_strokes) {
  // The paper's Fig. 8(a): a sphere that stays, lit by a light turning about it.
  const std::string dir = test::fresh_dir("hatch-coherence-light");
  test::write_sphere_off(dir);
  render_both("render sphere.off --fit --eye 0,-3,0.6 --up 0,0,1 --fov 35 --size 400x400 --hatch "
              "--light -1,-1,1 --light-turn 60 --frames 1-12",
              dir);
  const std::vector<double> on = carried(dir, "on-", 12), off = carried(dir, "off-", 12);
  EXPECT_GE(mean(on), 0.85);  // nothing moves but the tone
  for (double d : counts(dir + "/on.json", R"(moved_px": \{"median)")) EXPECT_LT(d, 0.01);
  for (double s : counts(dir + "/on.json", "moved_within_measure")) EXPECT_EQ(s, 1.0);
  EXPECT_GE(mean(on), 2.0 * mean(off));
  EXPECT_LE(mean(counts(dir + "/on.json", "tone_error")), 1.1 * mean(counts(dir + "/off.json", "tone_error")));
}

TEST(hatch_coherence, resume_renders_what_an_uninterrupted_run_does) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("hatch-coherence-resume");
  const std::string cmd = "render " + kTriceratops + kCamera + " --size 320x240 --turntable 16 --frames 1-6 -o r-####.svg";
  ASSERT_EQ(run_inkline(cmd, dir).code, 0);
  std::vector<std::string> whole;
  for (int k = 1; k <= 6; ++k) whole.push_back(test::slurp(test::frame_file(dir, "r-", k)));
  for (int k = 4; k <= 6; ++k) fs::remove(test::frame_file(dir, "r-", k));
  ASSERT_EQ(run_inkline(cmd + " --resume", dir).code, 0);
  for (int k = 1; k <= 6; ++k) EXPECT_EQ(test::slurp(test::frame_file(dir, "r-", k)), whole[size_t(k - 1)]) << "frame " << k;
}

TEST(hatch_coherence, born_and_dying_strokes_are_drawn_thinner_or_lighter) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("hatch-coherence-fade");
  const std::string cmd = "render " + kTriceratops + kCamera + " --size 320x240 --turntable 8 --frames 1-4";
  for (const char* fade : {"width", "opacity", "off"}) {
    const auto r = run_inkline(cmd + " --hatch-fade " + fade + " -o " + fade + "-####.svg", dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  // The first frame a run renders is drawn in full (here frame 1, without a pre-roll); later
  // frames hold new strokes, fading in. With the pre-roll, frame 1 holds them too.
  ASSERT_EQ(run_inkline(cmd + " --hatch-preroll 0 -o bare-####.svg --stats bare.json", dir).code, 0);
  EXPECT_EQ(test::slurp(test::frame_file(dir, "bare-", 1)).find("stroke-width:0.5;"), std::string::npos);
  EXPECT_NE(test::slurp(test::frame_file(dir, "bare-", 4)).find("stroke-width:0.5;"), std::string::npos);
  EXPECT_EQ(counts(dir + "/bare.json", "carried").at(0), 0.0);  // placed from nothing
  const std::string first = test::slurp(test::frame_file(dir, "width-", 1)), later = test::slurp(test::frame_file(dir, "width-", 4));
  EXPECT_NE(first.find("stroke-width:0.5;"), std::string::npos);
  EXPECT_NE(later.find("stroke-width:0.5;"), std::string::npos);
  EXPECT_NE(test::slurp(test::frame_file(dir, "opacity-", 4)).find("stroke-opacity:0.5;"), std::string::npos);
  const std::string plain = test::slurp(test::frame_file(dir, "off-", 4));
  EXPECT_EQ(plain.find("stroke-width:0.5;"), std::string::npos);
  EXPECT_EQ(plain.find("stroke-opacity:0.5;"), std::string::npos);
}

// The tone error is a --stats figure: measured when a stats file is written, left out
// otherwise, and the drawing the same either way.
TEST(hatch_coherence, the_tone_error_is_measured_only_for_stats_and_changes_nothing) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("hatch-coherence-tone-stats");
  const std::string cmd = "render " + kTriceratops + kCamera + " --size 320x240 --turntable 8 --frames 1-3";
  ASSERT_EQ(run_inkline(cmd + " -o plain-####.svg", dir).code, 0);
  ASSERT_EQ(run_inkline(cmd + " -o stats-####.svg --stats s.json", dir).code, 0);
  for (int k = 1; k <= 3; ++k)
    EXPECT_EQ(test::slurp(test::frame_file(dir, "plain-", k)), test::slurp(test::frame_file(dir, "stats-", k))) << "frame " << k;
  const std::vector<double> tone = counts(dir + "/s.json", "tone_error");
  ASSERT_EQ(tone.size(), 3u);
  for (double e : tone) EXPECT_GT(e, 0.0);
  EXPECT_NE(test::slurp(dir + "/s.json").find("\"hatch_tone_error\""), std::string::npos);
}
