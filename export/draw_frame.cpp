#include "export/draw_frame.h"

namespace inkline {
namespace {

void trace(cairo_t* cr, const Stroke& s) {
  if (s.points.empty()) return;
  cairo_move_to(cr, s.points[0].x, s.points[0].y);
  if (s.cubic) {
    for (size_t i = 1; i + 2 < s.points.size(); i += 3)
      cairo_curve_to(cr, s.points[i].x, s.points[i].y, s.points[i + 1].x, s.points[i + 1].y,
                     s.points[i + 2].x, s.points[i + 2].y);
  } else {
    for (size_t i = 1; i < s.points.size(); ++i) cairo_line_to(cr, s.points[i].x, s.points[i].y);
  }
  if (s.closed) cairo_close_path(cr);
}

}  // namespace

std::vector<DrawnLayer> draw_frame(cairo_t* cr, const Frame& frame) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  std::vector<DrawnLayer> drawn;
  size_t paths = 0;
  for (const Layer& layer : frame.layers) {
    drawn.push_back({layer.name, layer.kind, paths, 0});
    for (const Stroke& s : layer.strokes) {
      if (s.points.size() < 2) continue;
      ++paths;
      ++drawn.back().paths;
      cairo_new_path(cr);
      trace(cr, s);
      cairo_set_source_rgba(cr, s.color.r, s.color.g, s.color.b, s.color.a);
      if (s.paint == Paint::Fill) {
        cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
        cairo_fill(cr);
      } else {
        cairo_set_line_width(cr, s.width);
        cairo_set_dash(cr, s.dash.data(), int(s.dash.size()), s.dash_offset);
        cairo_stroke(cr);
      }
    }
  }
  return drawn;
}

}  // namespace inkline
