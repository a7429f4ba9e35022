#pragma once
// Looking at inkline's output as a user does, in tests: PNG files read back, and headless
// Chromium's screenshot of an animated SVG paused at an instant.
#include <cstdint>
#include <string>
#include <vector>

namespace inkline::test {

inline constexpr char kChromium[] = "/usr/bin/chromium";


/// Mean absolute difference per channel [levels of 0–255] under which Chromium's screenshot
/// of a frame counts as Cairo's PNG of it. Skia and Cairo antialias the same paths a little
/// differently along their edges: measured 0.11 and 0.12 on these 240×160 frames (Chromium
/// 156), against 7.6 for the other frame's PNG. Cairo's own drawing moved by a quarter pixel
/// differs by 0.42 (half a pixel 0.83, one pixel 1.66), so 0.4 leaves three times the
/// measured antialiasing and still fails a frame drawn a quarter pixel off (a wrong viewBox,
/// size or pixel centre).
inline constexpr double kSameFrameMeanDiff = 0.4;
/// Virtual time Chromium gives the page to load and run its script before the screenshot
/// [ms]; virtual time runs ahead while the page is idle, so this costs little real time.
inline constexpr int kVirtualTimeBudgetMs = 5000;
/// A Chromium run taking longer than this has hung [s].
inline constexpr int kChromiumTimeoutS = 60;
/// How close the SVG's clock must read the time the page set [s]: Chromium keeps SMIL time
/// in whole microseconds, and a frame period here is 250 ms.
inline constexpr double kClockToleranceS = 1e-3;


// An image as 8-bit RGB composited on white.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};


/// A PNG file as 8-bit RGB over white (empty when it cannot be read).
Image read_png(const std::string& path);

/// Mean absolute difference per channel of two images of one size [levels 0–255]; 255 and a
/// test failure when their sizes differ.
double mean_abs_diff(const Image& a, const Image& b);

/// Headless Chromium's screenshot of the SVG file dir/svg (a name relative to dir), its
/// animations paused at t seconds, width × height px; k numbers the page and its files in
/// dir. The page's background turns from red to white once the SVG's clock reads t, so a
/// white corner shows that the script ran.
Image screenshot(const std::string& dir, const std::string& svg, int width, int height, double t, int k);

}  // namespace inkline::test
