#include "export/encode_frame.h"

#include <algorithm>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cctype>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/units.h"
#include "export/draw_frame.h"
#include "export/xml_text.h"

namespace inkline {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Draws onto a surface (after an optional white background), scale surface units per
// output px, and returns the layers drawn.
std::vector<DrawnLayer> draw_and_finish(cairo_surface_t* surface, const Frame& frame, bool white,
                                        double scale, const std::string& path) {
  check_cairo(cairo_surface_status(surface), path);
  cairo_t* cr = cairo_create(surface);
  if (white) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  if (scale != 1.0) cairo_scale(cr, scale, scale);
  std::vector<DrawnLayer> drawn = draw_frame(cr, frame);
  const cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  check_cairo(st, path);
  return drawn;
}

// A layer's name as an XML id: letters, digits, '-' and '_' kept, anything else '-'; one
// that would not start with a letter gets "layer-" before it.
std::string layer_id(const std::string& name) {
  std::string id;
  for (const char c : name) id += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '-';
  if (id.empty() || !std::isalpha(static_cast<unsigned char>(id[0]))) id = "layer-" + id;
  return id;
}

// The SVG document around Cairo's drawing. Cairo writes its <svg> element, one group
// ("surface1") and in it one <path …/> line per path drawn, in order; it cannot name groups
// or give a size in mm. So the document is written here: the root with the page's size and
// the Inkscape namespace, <title>, <desc> and <metadata>, then each layer's paths, as Cairo
// drew them, in a top-level Inkscape layer (ids unique by a "-2", "-3" … suffix). Empty
// layers get none.
std::string svg_document(const std::string& cairo_svg, const std::vector<DrawnLayer>& layers,
                         const Frame& frame, const std::string& path) {
  const size_t root = cairo_svg.find("<svg");
  const size_t root_end = root == std::string::npos ? root : cairo_svg.find(">\n", root);
  const size_t group = root_end == std::string::npos ? root_end : cairo_svg.find("<g id=\"surface1\">\n", root_end);
  const size_t tail = cairo_svg.rfind("</g>\n</svg>");
  if (group != root_end + 2 || tail == std::string::npos || tail < group)
    throw InternalError(path + ": Cairo's SVG is not laid out as expected (<svg>, one group, paths)");
  const size_t body_at = group + std::string("<g id=\"surface1\">\n").size();
  const std::string body = cairo_svg.substr(body_at, tail - body_at);

  std::vector<size_t> starts, ends;  // of each <path …/> line of the body
  for (size_t at = body.find("<path "); at != std::string::npos; at = body.find("<path ", at + 1)) {
    const size_t close = body.find("/>", at);
    if (close == std::string::npos) break;
    starts.push_back(at);
    ends.push_back(close + 2 < body.size() && body[close + 2] == '\n' ? close + 3 : close + 2);
  }
  size_t drawn = 0;
  for (const DrawnLayer& l : layers) drawn += l.paths;
  if (drawn != starts.size())
    throw InternalError(path + ": Cairo wrote " + std::to_string(starts.size()) + " paths for " +
                        std::to_string(drawn) + " drawn");

  const PageBox box = page_box(frame);
  std::string out;
  out.reserve(body.size() + 1024 + 128 * layers.size());
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- Generator: inkline -->\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
         "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
         "xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" "
         "xmlns:cc=\"http://creativecommons.org/ns#\" xmlns:dc=\"http://purl.org/dc/elements/1.1/\" ";
  out += "width=\"" + box.svg_width + "\" height=\"" + box.svg_height + "\" viewBox=\"0 0 " +
         decimal(box.width_px) + " " + decimal(box.height_px) + "\" version=\"1.1\">\n";
  const std::string title = xml_text(frame.title), desc = xml_text(frame.description);
  if (!title.empty()) out += "<title>" + title + "</title>\n";
  if (!desc.empty()) out += "<desc>" + desc + "</desc>\n";
  out += "<metadata>\n<rdf:RDF>\n<cc:Work rdf:about=\"\">\n<dc:format>image/svg+xml</dc:format>\n"
         "<dc:type rdf:resource=\"http://purl.org/dc/dcmitype/StillImage\"/>\n";
  if (!title.empty()) out += "<dc:title>" + title + "</dc:title>\n";
  if (!desc.empty()) out += "<dc:description>" + desc + "</dc:description>\n";
  out += "</cc:Work>\n</rdf:RDF>\n</metadata>\n";
  std::set<std::string> ids;
  for (const DrawnLayer& l : layers) {
    if (l.paths == 0) continue;
    const std::string base = layer_id(l.name.empty() ? "layer" : l.name);
    std::string id = base;
    for (int k = 2; !ids.insert(id).second; ++k) id = base + "-" + std::to_string(k);
    out += "<g inkscape:groupmode=\"layer\" inkscape:label=\"" + xml_text(l.name.empty() ? id : l.name) +
           "\" id=\"" + id + "\">\n";
    out.append(body, starts[l.first_path], ends[l.first_path + l.paths - 1] - starts[l.first_path]);
    out += "</g>\n";
  }
  return out + "</svg>\n";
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

void set_pdf_metadata(cairo_surface_t* pdf_surface, const Frame& frame) {
  cairo_pdf_surface_set_metadata(pdf_surface, CAIRO_PDF_METADATA_CREATOR, "inkline");
  cairo_pdf_surface_set_metadata(pdf_surface, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
  if (!frame.title.empty()) cairo_pdf_surface_set_metadata(pdf_surface, CAIRO_PDF_METADATA_TITLE, frame.title.c_str());
  if (!frame.description.empty())
    cairo_pdf_surface_set_metadata(pdf_surface, CAIRO_PDF_METADATA_SUBJECT, frame.description.c_str());
}

PageBox page_box(const Frame& f) {
  PageBox b;
  if (f.paper_width_mm > 0.0 && f.paper_height_mm > 0.0) {
    b.width_px = f.paper_width_mm / f.mm_per_px, b.height_px = f.paper_height_mm / f.mm_per_px;
    b.width_pt = f.paper_width_mm / kMmPerPoint, b.height_pt = f.paper_height_mm / kMmPerPoint;
    b.pt_per_px = f.mm_per_px / kMmPerPoint;
    const double k = f.paper_in_inches ? kMmPerInch : 1.0;
    const char* unit = f.paper_in_inches ? "in" : "mm";
    b.svg_width = decimal(f.paper_width_mm / k) + unit, b.svg_height = decimal(f.paper_height_mm / k) + unit;
    return b;
  }
  b.width_px = b.width_pt = f.width, b.height_px = b.height_pt = f.height;
  b.svg_width = std::to_string(f.width) + "px", b.svg_height = std::to_string(f.height) + "px";
  return b;
}

std::string encode_frame(const Frame& frame, FileFormat format, const std::string& path) {
  std::string bytes;
  cairo_surface_t* s = nullptr;
  const PageBox box = page_box(frame);
  double scale = 1.0;
  switch (format) {
    case FileFormat::Svg:
      s = cairo_svg_surface_create_for_stream(append_to_string, &bytes, box.width_px, box.height_px);
      cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
      cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
      break;
    case FileFormat::Pdf:
      s = cairo_pdf_surface_create_for_stream(append_to_string, &bytes, box.width_pt, box.height_pt);
      set_pdf_metadata(s, frame);
      scale = box.pt_per_px;
      break;
    case FileFormat::Png:
      s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(std::ceil(box.width_px)), int(std::ceil(box.height_px)));
      break;
  }
  const std::vector<DrawnLayer> layers = draw_and_finish(s, frame, format == FileFormat::Png, scale, path);  // previews on white paper
  cairo_status_t st = CAIRO_STATUS_SUCCESS;
  if (format == FileFormat::Png) st = cairo_surface_write_to_png_stream(s, append_to_string, &bytes);
  cairo_surface_finish(s);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(s);
  cairo_surface_destroy(s);
  check_cairo(st, path);
  return format == FileFormat::Svg ? svg_document(renumber_svg_surfaces(bytes), layers, frame, path) : bytes;
}

}  // namespace inkline
