#include "export/accuracy_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cairo.h>

#include "core/errors.h"
#include "core/math.h"
#include "core/temp_file.h"

namespace inkline {

void write_accuracy_plot(const std::string& png_path, const std::vector<PlotSeries>& series,
                         const std::string& title, const std::string& x_label,
                         const std::string& y_label, double y_min, int width, int height) {
  static const double palette[][3] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17},
                                      {0.58, 0.40, 0.74}, {1.00, 0.50, 0.05}, {0.55, 0.34, 0.29}};
  double x_lo = INFINITY, x_hi = -INFINITY;
  for (const auto& s : series)
    for (const auto& p : s.points)
      if (p.x > 0) x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
  if (!(x_lo < x_hi)) x_lo = 1, x_hi = 10;
  const double lx0 = std::floor(std::log10(x_lo)), lx1 = std::ceil(std::log10(x_hi));
  const double L = 80, R = 230, T = 50, B = 60;  // margins [px]
  const double pw = width - L - R, ph = height - T - B;
  auto X = [&](double x) { return L + (std::log10(x) - lx0) / (lx1 - lx0) * pw; };
  auto Y = [&](double y) { return T + (1.0 - (y - y_min) / (1.0 - y_min)) * ph; };

  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  char buf[64];

  // Axes, grid and tick labels.
  cairo_set_line_width(cr, 1);
  for (double e = lx0; e <= lx1; ++e)
    for (int m = 1; m < 10; ++m) {
      const double x = std::pow(10.0, e) * m;
      if (x > std::pow(10.0, lx1) * 1.0001) break;
      cairo_set_source_rgb(cr, m == 1 ? 0.75 : 0.92, m == 1 ? 0.75 : 0.92, m == 1 ? 0.75 : 0.92);
      cairo_move_to(cr, X(x), T);
      cairo_line_to(cr, X(x), T + ph);
      cairo_stroke(cr);
      if (m == 1) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        std::snprintf(buf, sizeof buf, "%g", x);
        cairo_move_to(cr, X(x) - 10, T + ph + 18);
        cairo_show_text(cr, buf);
      }
    }
  const int ny = 5;
  for (int i = 0; i <= ny; ++i) {
    const double y = y_min + (1.0 - y_min) * i / ny;
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, L, Y(y));
    cairo_line_to(cr, L + pw, Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    std::snprintf(buf, sizeof buf, "%.3f", y);
    cairo_move_to(cr, L - 48, Y(y) + 4);
    cairo_show_text(cr, buf);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, L, T, pw, ph);
  cairo_stroke(cr);
  cairo_move_to(cr, L + pw / 2 - 80, height - 15);
  cairo_show_text(cr, x_label.c_str());
  cairo_save(cr);
  cairo_move_to(cr, 20, T + ph / 2 + 60);
  cairo_rotate(cr, -kPi / 2);
  cairo_show_text(cr, y_label.c_str());
  cairo_restore(cr);
  cairo_set_font_size(cr, 16);
  cairo_move_to(cr, L, 30);
  cairo_show_text(cr, title.c_str());
  cairo_set_font_size(cr, 11);

  // Series, clipped to the plot box; legend on the right.
  for (size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const double* c = palette[size_t(s.color) % 6];
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_set_line_width(cr, 2);
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    cairo_save(cr);
    cairo_rectangle(cr, L, T, pw, ph);
    cairo_clip(cr);
    bool first = true;
    for (const auto& p : s.points) {
      if (!(p.x > 0)) continue;
      const double py = std::max(p.y, y_min - 0.02 * (1 - y_min));
      if (first) cairo_move_to(cr, X(p.x), Y(py));
      else cairo_line_to(cr, X(p.x), Y(py));
      first = false;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    for (const auto& p : s.points) {
      if (!(p.x > 0)) continue;
      const double py = std::max(p.y, y_min - 0.02 * (1 - y_min));
      cairo_arc(cr, X(p.x), Y(py), 3.5, 0, 2 * kPi);
      cairo_fill(cr);
      cairo_move_to(cr, X(p.x) + 5, Y(py) - 5);
      cairo_show_text(cr, p.label.c_str());
    }
    cairo_restore(cr);
    if (s.name.empty()) continue;  // markers only, no legend entry
    const double ly = T + 10 + 20 * double(k);
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    cairo_move_to(cr, L + pw + 15, ly);
    cairo_line_to(cr, L + pw + 45, ly);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, L + pw + 52, ly + 4);
    cairo_show_text(cr, s.name.c_str());
  }
  cairo_destroy(cr);

  make_parent_folders(png_path);
  TempFile tmp(png_path);
  const cairo_status_t st = cairo_surface_write_to_png(surf, tmp.path().c_str());
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(png_path, "cannot write the PNG");
  tmp.commit();
}

}  // namespace inkline
