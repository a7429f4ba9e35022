#include "export/encode_frame.h"

#include <algorithm>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cctype>
#include <set>
#include <string>
#include <vector>

#include "core/errors.h"
#include "export/draw_frame.h"

namespace inkline {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Draws onto a surface (after an optional white background) and returns the layers drawn.
std::vector<DrawnLayer> draw_and_finish(cairo_surface_t* surface, const Frame& frame, bool white,
                                        const std::string& path) {
  check_cairo(cairo_surface_status(surface), path);
  cairo_t* cr = cairo_create(surface);
  if (white) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  std::vector<DrawnLayer> drawn = draw_frame(cr, frame);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  check_cairo(st, path);
  return drawn;
}

// Cairo writes one <path …/> line per path drawn, in order, and cannot name groups: wrap
// each layer's paths in a <g id="its name"> (ids made unique by a "-2", "-3" … suffix), so
// that the hatching and the lines can be told apart in the file. Empty layers get none.
std::string group_svg_layers(const std::string& svg, const std::vector<DrawnLayer>& layers,
                             const std::string& path) {
  std::vector<size_t> starts, ends;  // of each <path …/> line
  for (size_t at = svg.find("<path "); at != std::string::npos; at = svg.find("<path ", at + 1)) {
    const size_t close = svg.find("/>", at);
    if (close == std::string::npos) break;
    starts.push_back(at);
    ends.push_back(svg[close + 2] == '\n' ? close + 3 : close + 2);
  }
  size_t drawn = 0;
  for (const DrawnLayer& l : layers) drawn += l.paths;
  if (drawn != starts.size())
    throw InternalError(path + ": Cairo wrote " + std::to_string(starts.size()) + " paths for " +
                        std::to_string(drawn) + " drawn");
  std::string out;
  out.reserve(svg.size() + 64 * layers.size());
  std::set<std::string> ids;
  size_t from = 0;
  for (const DrawnLayer& l : layers) {
    if (l.paths == 0) continue;
    std::string id = l.name.empty() ? "layer" : l.name;
    for (int k = 2; !ids.insert(id).second; ++k) id = (l.name.empty() ? "layer" : l.name) + "-" + std::to_string(k);
    const size_t first = starts[l.first_path], last = ends[l.first_path + l.paths - 1];
    out.append(svg, from, first - from);
    out += "<g id=\"" + id + "\">\n";
    out.append(svg, first, last - first);
    out += "</g>\n";
    from = last;
  }
  out.append(svg, from, std::string::npos);
  return out;
}

// Cairo names SVG groups after a process-wide surface counter ("surface17"); renumber them
// in order of appearance so that a file depends only on its frame.
std::string renumber_svg_surfaces(const std::string& svg) {
  static const std::string kName = "surface";
  std::vector<std::string> seen;
  std::string out;
  out.reserve(svg.size());
  size_t i = 0;
  while (true) {
    const size_t at = svg.find(kName, i);
    if (at == std::string::npos) break;
    size_t end = at + kName.size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    out.append(svg, i, at - i);
    const std::string name = svg.substr(at, end - at);
    if (end == at + kName.size()) {
      out += name;
    } else {
      auto it = std::find(seen.begin(), seen.end(), name);
      if (it == seen.end()) it = seen.insert(seen.end(), name);
      out += kName + std::to_string(it - seen.begin() + 1);
    }
    i = end;
  }
  out.append(svg, i, std::string::npos);
  return out;
}

}  // namespace

void check_cairo(cairo_status_t st, const std::string& path) {
  if (st == CAIRO_STATUS_SUCCESS) return;
  if (st == CAIRO_STATUS_WRITE_ERROR || st == CAIRO_STATUS_FILE_NOT_FOUND)
    throw InputError(path, std::string("cannot write: ") + cairo_status_to_string(st));
  throw InternalError(path + ": cairo: " + cairo_status_to_string(st));
}

void set_pdf_metadata(cairo_surface_t* pdf_surface) {
  cairo_pdf_surface_set_metadata(pdf_surface, CAIRO_PDF_METADATA_CREATOR, "inkline");
  cairo_pdf_surface_set_metadata(pdf_surface, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
}

std::string encode_frame(const Frame& frame, FileFormat format, const std::string& path) {
  std::string bytes;
  cairo_surface_t* s = nullptr;
  switch (format) {
    case FileFormat::Svg:
      s = cairo_svg_surface_create_for_stream(append_to_string, &bytes, frame.width, frame.height);
      cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
      cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
      break;
    case FileFormat::Pdf:
      s = cairo_pdf_surface_create_for_stream(append_to_string, &bytes, frame.width, frame.height);
      set_pdf_metadata(s);
      break;
    case FileFormat::Png:
      s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, frame.width, frame.height);
      break;
  }
  const std::vector<DrawnLayer> layers = draw_and_finish(s, frame, format == FileFormat::Png, path);  // previews on white paper
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (format == FileFormat::Png) st = cairo_surface_write_to_png_stream(s, append_to_string, &bytes);
  cairo_surface_finish(s);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  check_cairo(st, path);
  return format == FileFormat::Svg ? group_svg_layers(renumber_svg_surfaces(bytes), layers, path) : bytes;
}

}  // namespace inkline
