// Strokes that hold still across frames (issue "Strokes that hold still"): the crawl of a
// dashed turntable measured on the SVG files inkline wrote (tests/support/dash_crawl.h),
// with coherence on and off, the dash period under a zoom, --resume, and the sine wave.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "export/svg_diff.h"
#include "scene/procedural_mesh.h"
#include "support/cli.h"
#include "support/dash_crawl.h"
#include "support/scenes.h"

namespace fs = std::filesystem;
using namespace inkline;
using test::run_inkline;

namespace {

const std::string kTriceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";
// The turntable: the foundation camera, 2° a frame.
const std::string kTurntable = " --fit --eye 2.5,-2.5,1.8 --up 0,0,1 --fov 35 --size 512x512 --turntable 40";

// The jumped share of each frame pair of frames 1..n written as dir/prefix-####.svg.
std::vector<double> jumped(const std::string& dir, const std::string& prefix, int n, double period = 16.0) {
  std::vector<double> out;
  std::vector<glm::dvec2> before = test::dash_centres(test::frame_file(dir, prefix, 1));
  for (int k = 2; k <= n; ++k) {
    const std::vector<glm::dvec2> next = test::dash_centres(test::frame_file(dir, prefix, k));
    EXPECT_FALSE(next.empty()) << "frame " << k;
    out.push_back(test::jumped_share(before, next, period / 8.0));
    before = next;
  }
  return out;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

}  // namespace

TEST(dash_crawl, jumped_share_counts_centres_with_no_neighbour_before) {
  const std::vector<glm::dvec2> before = {{0, 0}, {16, 0}, {32, 0}};
  EXPECT_DOUBLE_EQ(test::jumped_share(before, {{0.5, 0}, {16, 1.9}, {32, 2.5}}, 2.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(test::jumped_share(before, {}, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(test::jumped_share({}, {{1, 1}}, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(test::jumped_share(before, {{8, 0}, {24, 0}}, 2.0), 1.0);  // moved half a period
}

TEST(dash_crawl, jump_causes_tell_why_each_dash_jumped) {
  const std::string dir = test::fresh_dir("dash-crawl-causes");
  auto svg = [&](const std::string& name, const std::vector<std::string>& paths) {
    std::ofstream f(dir + "/" + name);
    f << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\">\n";
    for (const std::string& p : paths) f << p << "\n";
    f << "</svg>\n";
    return dir + "/" + name;
  };
  auto path = [](double offset, const std::string& d) {
    return "<path style=\"fill:none;stroke:black;stroke-dasharray:8,8;stroke-dashoffset:" + std::to_string(offset) +
           "\" d=\"" + d + "\"/>";
  };
  // Frame k: centres at x = 0, 16, 32 on y = 0 and at 0, 16 on y = 20 (32 lies past its end).
  const std::string a = svg("a.svg", {path(4, "M 0 0 L 40 0"), path(4, "M 0 20 L 30 20")});
  // Frame k+1: the first pattern moved 6 px along (centres 6, 22 inside, 38 at the end), the
  // second line longer (its centre at 32 now on it), and a line of its own.
  const std::string b = svg("b.svg", {path(-2, "M 0 0 L 40 0"), path(4, "M 0 20 L 34 20"), path(4, "M 0 60 L 20 60")});
  const test::JumpCauses c = test::jump_causes(a, b, 2.0);
  EXPECT_EQ(c.dashes, 8u);
  EXPECT_EQ(c.jumped, 6u);
  EXPECT_EQ(c.pattern_inside, 2u);
  EXPECT_EQ(c.pattern_at_end, 1u);
  EXPECT_EQ(c.end_crossed, 1u);
  EXPECT_EQ(c.line_moved, 2u);
  EXPECT_EQ(c.no_line, 2u);  // the line of its own
  EXPECT_DOUBLE_EQ(test::jumped_share(test::dash_centres(a), test::dash_centres(b), 2.0), 6.0 / 8.0);
}

TEST(coherence, dashes_hold_still_where_the_outline_does) {
  const std::string dir = test::fresh_dir("coherence-sphere");
  const std::string mesh = test::write_sphere_off(dir);
  for (const char* mode : {"on", "off"}) {
    const auto r = run_inkline("render " + mesh + kTurntable + " --frames 1-20 --style dashed --coherence " +
                                   mode + " -o " + mode + "-####.svg",
                               dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const std::vector<double> on = jumped(dir, "on-", 20), off = jumped(dir, "off-", 20);
  // The outline is the same circle in every frame: with the phases carried, no dash moves;
  // restarted on every stroke, most do.
  EXPECT_LE(mean(on), 0.03);
  EXPECT_LE(*std::max_element(on.begin(), on.end()), 0.05);
  EXPECT_GT(mean(off), 0.5);
}

TEST(coherence, the_triceratops_turntable_crawls_far_less_than_without) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("coherence-triceratops");
  for (const char* mode : {"on", "off"}) {
    const auto r = run_inkline("render " + kTriceratops + kTurntable + " --frames 1-20 --style dashed --coherence " +
                                   mode + " -o " + mode + "-####.svg --stats " + mode + ".json",
                               dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const double on = mean(jumped(dir, "on-", 20)), off = mean(jumped(dir, "off-", 20));
  // Measured (docs/accuracy.md, "Coherence"): 0.023 on, 0.78 off; the goal: a
  // quarter of Freestyle's 0.103.
  EXPECT_LE(on, 0.03);
  EXPECT_LE(on, 0.25 * off);
  // The stats say where the phases came from.
  const std::string stats = test::slurp(dir + "/on.json");
  for (const char* key : {"\"particles\"", "\"phase_from_previous\"", "\"phase_change_px\"", "\"spread\"", "\"cut_paths\"",
                          "\"centres_held\"", "\"centres_carried\"", "\"centres_inserted\"",
                          "\"centres_joined\"", "\"centres_cut_paths\""})
    EXPECT_NE(stats.find(key), std::string::npos) << key;
}

TEST(coherence, non_stretching_dashes_keep_their_length_and_when_asked_their_period_through_a_zoom) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("coherence-zoom");
  const std::string zoom = "render " + kTriceratops + kTurntable + " --zoom 2 --frames 1-12 --style dashed ";
  for (const char* carry : {"centres", "image"}) {
    SCOPED_TRACE(carry);
    const std::string prefix = std::string(carry) + "-";
    const auto r = run_inkline(zoom + "--phase-carry " + carry + " -o " + prefix + "####.svg", dir);
    ASSERT_EQ(r.code, 0) << r.output;
    for (int k = 1; k <= 12; ++k) {
      // Every dash is half the period long on screen, whatever the zoom (within 1 %).
      const std::string file = test::frame_file(dir, prefix, k);
      const std::vector<double> lengths = test::dash_lengths(file);
      ASSERT_GT(lengths.size(), 20u) << "frame " << k;
      for (double len : lengths) EXPECT_NEAR(len, 8.0, 0.08) << "frame " << k;
      // The period: image carrying keeps it (within 1 %); held centres let the gaps vary
      // from 0.75 to 1.5 periods (particles/centre_phase.h), never more, never less.
      const std::vector<double> spacings = test::dash_spacings(file);
      ASSERT_GT(spacings.size(), 10u) << "frame " << k;
      for (double d : spacings) {
        if (std::string(carry) == "image") {
          EXPECT_NEAR(d, 16.0, 0.16) << "frame " << k;
        } else {
          EXPECT_GE(d, 12.0 - 0.05) << "frame " << k;
          EXPECT_LT(d, 24.0 + 0.05) << "frame " << k;
        }
      }
    }
  }
}

TEST(coherence, resume_renders_what_an_uninterrupted_run_does) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("coherence-resume");
  const std::string cmd = "render " + kTriceratops + kTurntable + " --frames 1-8 --style dashed -o r-####.svg";
  ASSERT_EQ(run_inkline(cmd, dir).code, 0);
  std::vector<std::string> whole;
  for (int k = 1; k <= 8; ++k) whole.push_back(test::slurp(test::frame_file(dir, "r-", k)));
  for (int k = 5; k <= 8; ++k) fs::remove(test::frame_file(dir, "r-", k));
  ASSERT_EQ(run_inkline(cmd + " --resume", dir).code, 0);
  for (int k = 1; k <= 8; ++k) EXPECT_EQ(test::slurp(test::frame_file(dir, "r-", k)), whole[size_t(k - 1)]) << "frame " << k;
}

TEST(coherence, a_sine_wave_outline_holds_still_on_a_turning_sphere) {
  const std::string dir = test::fresh_dir("coherence-sine");
  const std::string mesh = test::write_sphere_off(dir);
  for (const char* mode : {"on", "off"}) {
    const auto r = run_inkline("render " + mesh + kTurntable + " --frames 1-4 --style sine --coherence " + mode +
                                   " -o " + mode + "-####.svg",
                               dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  DiffOptions d;
  d.tol_px = 0.5;
  for (int k = 2; k <= 4; ++k) {
    const auto on = diff_geometry(read_svg_geometry(test::frame_file(dir, "on-", k - 1)), read_svg_geometry(test::frame_file(dir, "on-", k)), d);
    const auto off = diff_geometry(read_svg_geometry(test::frame_file(dir, "off-", k - 1)), read_svg_geometry(test::frame_file(dir, "off-", k)), d);
    EXPECT_GT(on.f1, 0.99) << "frame " << k;
    EXPECT_LT(off.f1, 0.9) << "frame " << k;
  }
}
