// A browser plays the animated SVG of a SequenceFile: headless Chromium shows the SVG through
// <object>, paused at an instant inside frame k (pauseAnimations, setCurrentTime), and its
// screenshot is the PNG that write_frame draws for frame k, up to antialiasing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "export/sequence_file.h"
#include "export/sequence_frames.h"
#include "export/write_frame.h"
#include "support/browser.h"
#include "support/scenes.h"

using namespace inkline;
namespace fs = std::filesystem;

namespace {

constexpr int kFrames = 5;
constexpr double kFps = 4.0;  // [1/s]

using test::Image;
using test::kChromium;
using test::kSameFrameMeanDiff;
using test::mean_abs_diff;
using test::read_png;
using test::screenshot;

}  // namespace

TEST(animated_svg, chromium_shows_each_frame_in_its_turn) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium is not installed: ./setup.sh test installs it";
  const std::string dir = test::fresh_dir("animated-svg");
  SequenceFile seq(dir + "/anim.svg", kFrames, kFps);
  for (int i = 0; i < kFrames; ++i) seq.add(test::ring_frame(i));
  seq.finish();
  seq.commit();
  std::vector<Image> cairo, chromium;
  for (int k = 0; k < 2; ++k) {
    const Frame f = test::ring_frame(k);
    write_frame(f, dir + "/frame-" + std::to_string(k) + ".png");
    cairo.push_back(read_png(dir + "/frame-" + std::to_string(k) + ".png"));
    // Inside frame k, one frame period after the instant inside frame k - 1.
    chromium.push_back(screenshot(dir, "anim.svg", f.width, f.height, (k + 0.5) / kFps, k));
    ASSERT_EQ(chromium[k].width, f.width);
    ASSERT_EQ(chromium[k].height, f.height);
    const uint8_t* corner = chromium[k].rgb.data();
    ASSERT_TRUE(corner[0] == 255 && corner[1] == 255 && corner[2] == 255)
        << "the page's script did not set the SVG's time (red background): " << dir;
  }
  const double apart = mean_abs_diff(chromium[0], chromium[1]);
  EXPECT_GT(apart, kSameFrameMeanDiff);  // the two instants show different frames
  for (int k = 0; k < 2; ++k) {
    const double same = mean_abs_diff(chromium[k], cairo[k]), other = mean_abs_diff(chromium[k], cairo[1 - k]);
    EXPECT_LT(same, kSameFrameMeanDiff) << "frame " << k << ": " << dir;
    EXPECT_GT(other, kSameFrameMeanDiff) << "frame " << k;
    std::printf("animated_svg: frame %d: mean |Chromium - Cairo| %.3f, against the other frame %.3f, between the instants %.3f\n",
                k, same, other, apart);
  }
}
