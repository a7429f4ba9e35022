#include "pipeline/sheet.h"

namespace inkline {

FrameResult render_sheet(const PreparedScene& prepared, const FrameOptions& opt, SceneRenderers& renderers,
                         int width, int height, int frame_number) {
  FrameResult out;
  out.stats.frame = frame_number;
  out.frame.number = frame_number;
  out.frame.width = width, out.frame.height = height;
  out.frame.mm_per_px = opt.mm_per_px;
  out.frame.title = opt.page.title, out.frame.description = opt.page.description;
  for (const SheetView& v : prepared.sheet) {
    FrameOptions o = opt;
    o.page.offset_px = v.offset_px;  // render_frame puts its image there on the paper
    o.plot.enabled = false;          // the whole sheet is plotted below, a layer per pen
    FrameResult r = render_frame(prepared.geometry, v.camera, o, renderers, frame_number);
    if (!opt.page.on_paper) r.frame.translate(v.offset_px);  // no paper: the image is the sheet, moved here
    out.frame.paper_width_mm = r.frame.paper_width_mm, out.frame.paper_height_mm = r.frame.paper_height_mm;
    out.frame.paper_in_inches = r.frame.paper_in_inches;
    for (Layer& l : r.frame.layers) {
      l.name = v.view + " " + l.name;
      out.frame.layers.push_back(std::move(l));
    }
    for (const auto& [k, ms] : r.stats.ms) out.stats.add_ms(v.view + "." + k, ms);
    for (const auto& [k, n] : r.stats.counts) out.stats.add_count(v.view + "." + k, n);
  }
  if (opt.plot.enabled) plot_in_place(out.frame, opt.plot, out.stats);  // the views ordered together, pen by pen
  return out;
}

}  // namespace inkline
