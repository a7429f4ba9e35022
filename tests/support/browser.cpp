#include "support/browser.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/scenes.h"

namespace fs = std::filesystem;

namespace inkline::test {
namespace {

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

}  // namespace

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


}  // namespace inkline::test
