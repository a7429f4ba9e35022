#include "plot/plot_frame.h"

#include "core/timer.h"
#include "plot/collect_pens.h"
#include "plot/join_paths.h"
#include "plot/order_paths.h"
#include "plot/remove_overlaps.h"

namespace inkline {

std::vector<std::pair<std::string, double>> plot_count_list(const PlotCounts& c) {
  return {{"pen_down_mm", c.pen_down_mm},
          {"pen_up_mm", c.pen_up_mm},
          {"paths", double(c.paths)},
          {"pen_up_mm_before", c.pen_up_mm_before},
          {"pen_up_mm_greedy", c.pen_up_mm_greedy},
          {"paths_before", double(c.paths_before)},
          {"strokes", double(c.strokes)},
          {"pens", double(c.pens)},
          {"joins", double(c.joins)},
          {"overlap_pieces", double(c.overlap_pieces)},
          {"overlap_mm", c.overlap_mm},
          {"dashes", double(c.dashes)},
          {"fills_outlined", double(c.fills_outlined)},
          {"passes", double(c.passes)}};
}

PlotFrame plot_frame(const Frame& frame, const PlotOptions& opt) {
  PlotFrame out;
  PlotCounts& c = out.counts;
  {
    Frame empty = frame;  // everything but the layers: size, paper, metadata
    empty.layers.clear();
    out.frame = std::move(empty);
  }
  const double mm = frame.mm_per_px;
  const glm::dvec2 home(0.0);

  Timer t;
  plot::CollectedPens pens = plot::collect_pens(frame);
  c.strokes = pens.strokes;
  c.fills_outlined = pens.fills_outlined;
  c.dashes = pens.dashes;
  c.pens = pens.pens.size();
  out.ms.emplace_back("plot_collect", t.ms());

  double overlaps_ms = 0.0, join_ms = 0.0, order_ms = 0.0;
  const double join_px = mm > 0.0 ? opt.join_mm / mm : 0.0;
  plot::OrderOptions order;
  order.passes = opt.improve_passes;
  order.neighbours = opt.neighbours;
  for (size_t i = 0; i < pens.pens.size(); ++i) {
    plot::PenPaths& pp = pens.pens[i];
    t.restart();
    plot::Overlaps ov = plot::remove_overlaps(pp.paths);
    pp.paths.clear();
    c.overlap_pieces += ov.pieces;
    c.overlap_mm += ov.removed_px * mm;
    c.paths_before += ov.paths.size();
    overlaps_ms += t.ms();

    t.restart();
    plot::Joined joined = plot::join_paths(ov.paths, join_px);
    c.joins += joined.joins;
    join_ms += t.ms();

    t.restart();
    plot::Ordered ordered = plot::order_paths(joined.paths, home, order);
    c.pen_up_mm_before += ordered.travel_before_px * mm;
    c.pen_up_mm_greedy += ordered.travel_greedy_px * mm;
    c.pen_up_mm += ordered.travel_px * mm;
    c.passes += ordered.passes;
    order_ms += t.ms();

    Layer layer = make_layer(pp.kind, "pen-" + std::to_string(i + 1));
    layer.strokes.reserve(ordered.paths.size());
    for (plot::Polyline& p : ordered.paths) {
      c.pen_down_mm += plot::polyline_length(p) * mm;
      Stroke s;
      s.points = std::move(p);
      s.width = pp.pen.width;
      s.color = pp.pen.color;
      layer.strokes.push_back(std::move(s));
    }
    c.paths += layer.strokes.size();
    out.frame.layers.push_back(std::move(layer));  // pens in the order first drawn with
  }
  out.ms.emplace_back("plot_overlaps", overlaps_ms);
  out.ms.emplace_back("plot_join", join_ms);
  out.ms.emplace_back("plot_order", order_ms);
  return out;
}

}  // namespace inkline
