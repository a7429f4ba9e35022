// A browser plays the animated SVG of a SequenceFile: headless Chromium shows the SVG through
// <object>, paused at an instant inside frame k (pauseAnimations, setCurrentTime), and its
// screenshot is the PNG that write_frame draws for frame k, up to antialiasing.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "export/sequence_file.h"
#include "export/sequence_frames.h"
#include "export/write_frame.h"
#include "support/scenes.h"

using namespace inkline;
namespace fs = std::filesystem;

namespace {

constexpr char kChromium[] = "/usr/bin/chromium";
constexpr int kFrames = 5;
constexpr double kFps = 4.0;  // [1/s]

/// Mean absolute difference per channel [levels of 0–255] under which Chromium's screenshot
/// of a frame counts as Cairo's PNG of it. Skia and Cairo antialias the same paths a little
/// differently along their edges: measured 0.11 and 0.12 on these 240×160 frames (Chromium
/// 156), against 7.6 for the other frame's PNG. Cairo's own drawing moved by a quarter pixel
/// differs by 0.42 (half a pixel 0.83, one pixel 1.66), so 0.4 leaves three times the
/// measured antialiasing and still fails a frame drawn a quarter pixel off (a wrong viewBox,
/// size or pixel centre).
constexpr double kSameFrameMeanDiff = 0.4;
/// Virtual time Chromium gives the page to load and run its script before the screenshot
/// [ms]; virtual time runs ahead while the page is idle, so this costs little real time.
constexpr int kVirtualTimeBudgetMs = 5000;
/// A Chromium run taking longer than this has hung [s].
constexpr int kChromiumTimeoutS = 60;
/// How close the SVG's clock must read the time the page set [s]: Chromium keeps SMIL time
/// in whole microseconds, and a frame period here is 250 ms.
constexpr double kClockToleranceS = 1e-3;

// An image as 8-bit RGB composited on white.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

Image read_png(const std::string& path) {
  Image img;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    img.width = cairo_image_surface_get_width(s);
    img.height = cairo_image_surface_get_height(s);
    const bool alpha = cairo_image_surface_get_format(s) == CAIRO_FORMAT_ARGB32;
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const uint32_t p = reinterpret_cast<const uint32_t*>(data + y * stride)[x];
        const int a = alpha ? int(p >> 24) : 255;
        for (const int shift : {16, 8, 0}) img.rgb.push_back(uint8_t(((p >> shift) & 255) + 255 - a));  // premultiplied, over white
      }
  }
  cairo_surface_destroy(s);
  return img;
}

double mean_abs_diff(const Image& a, const Image& b) {
  EXPECT_EQ(a.rgb.size(), b.rgb.size());
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 255;
  double sum = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / a.rgb.size();
}

// The page showing the SVG through <object>, its animations paused at t s. Its background
// turns from red to white once the SVG's clock reads t (the clock starts after the load
// event, so the time set there is read back on a later frame), so a screenshot shows
// whether the script ran.
std::string page(const std::string& svg, int width, int height, double t) {
  std::ostringstream html;
  html.precision(17);
  html << "<!DOCTYPE html>\n<html><head><style>\n"
       << "html, body { margin: 0; padding: 0; overflow: hidden; background: #f00; }\n"
       << "object { display: block; }\n</style></head><body>\n"
       << "<object id=\"svg\" type=\"image/svg+xml\" data=\"" << svg << "\" width=\"" << width
       << "\" height=\"" << height << "\"></object>\n<script>\n"
       << "const t = " << t << ", tolerance = " << kClockToleranceS << ";\n"
       << "const object = document.getElementById('svg');\n"
       << "object.addEventListener('load', () => {\n"
       << "  const svg = object.contentDocument.documentElement;\n"
       << "  svg.pauseAnimations();\n"
       << "  svg.setCurrentTime(t);\n"
       << "  const settle = () => {\n"
       << "    if (Math.abs(svg.getCurrentTime() - t) < tolerance) document.body.style.background = '#fff';\n"
       << "    else { svg.setCurrentTime(t); requestAnimationFrame(settle); }\n"
       << "  };\n"
       << "  requestAnimationFrame(settle);\n"
       << "});\n</script></body></html>\n";
  return html.str();
}

// Headless Chromium's screenshot of dir/svg paused at t s, at the frame's size. file://
// pages are each their own origin to Chromium: --allow-file-access-from-files lets the page
// reach the SVG document in its <object>.
Image screenshot(const std::string& dir, const std::string& svg, int width, int height, double t, int k) {
  const std::string name = dir + "/page-" + std::to_string(k);
  std::ofstream(name + ".html") << page(svg, width, height, t);
  std::ostringstream cmd;
  cmd << "HOME='" << dir << "' timeout " << kChromiumTimeoutS << " " << kChromium
      << " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars"
         " --allow-file-access-from-files --force-device-scale-factor=1"
      << " --user-data-dir='" << name << "-profile' --window-size=" << width << "," << height
      << " --virtual-time-budget=" << kVirtualTimeBudgetMs << " --screenshot='" << name << ".png'"
      << " 'file://" << name << ".html' >'" << name << ".log' 2>&1";
  const int status = std::system(cmd.str().c_str());
  EXPECT_EQ(status, 0) << cmd.str() << "\n" << test::slurp(name + ".log");
  std::error_code ec;
  fs::remove_all(name + "-profile", ec);  // a few MB each; the page, log and screenshot stay
  return read_png(name + ".png");
}

}  // namespace

TEST(animated_svg, chromium_shows_each_frame_in_its_turn) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium is not installed: ./setup.sh test installs it";
  const std::string dir = test::fresh_dir("animated-svg");
  SequenceFile seq(dir + "/anim.svg", kFrames, kFps);
  for (int i = 0; i < kFrames; ++i) seq.add(test::ring_frame(i));
  seq.finish();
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
