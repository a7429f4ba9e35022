#include "export/write_frame.h"

#include <algorithm>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <filesystem>

#include "core/errors.h"
#include "core/temp_file.h"
#include "export/draw_frame.h"

namespace fs = std::filesystem;

namespace inkline {
namespace {

void check_status(cairo_status_t st, const std::string& path) {
  if (st == CAIRO_STATUS_SUCCESS) return;
  if (st == CAIRO_STATUS_WRITE_ERROR || st == CAIRO_STATUS_FILE_NOT_FOUND)
    throw InputError(path, std::string("cannot write: ") + cairo_status_to_string(st));
  throw InternalError(path + ": cairo: " + cairo_status_to_string(st));
}

// Draws into a vector surface (SVG or PDF) and finishes it.
void write_vector(cairo_surface_t* surface, const Frame& frame, const std::string& path) {
  check_status(cairo_surface_status(surface), path);
  cairo_t* cr = cairo_create(surface);
  draw_frame(cr, frame);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  check_status(st, path);
}

void write_png(const Frame& frame, const std::string& tmp, const std::string& path) {
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, frame.width, frame.height);
  check_status(cairo_surface_status(surface), path);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);  // previews on white paper
  cairo_paint(cr);
  draw_frame(cr, frame);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png(surface, tmp.c_str());
  cairo_surface_destroy(surface);
  check_status(st, path);
}

}  // namespace

FileFormat format_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg") return FileFormat::Svg;
  if (ext == ".pdf") return FileFormat::Pdf;
  if (ext == ".png") return FileFormat::Png;
  throw InputError(path, "unknown output format '" + ext + "' (use .svg, .pdf or .png)");
}

std::string expand_pattern(const std::string& pattern, int frame_number) {
  std::string out;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern[i] != '#') {
      out += pattern[i++];
      continue;
    }
    size_t run = 0;
    while (i + run < pattern.size() && pattern[i + run] == '#') ++run;
    std::string num = std::to_string(frame_number);
    if (num.size() < run) num.insert(0, run - num.size(), '0');
    out += num;
    i += run;
  }
  return out;
}

void write_frame(const Frame& frame, const std::string& path) {
  const FileFormat format = format_of(path);
  make_parent_folders(path);
  TempFile tmp(path);
  switch (format) {
    case FileFormat::Svg: {
      cairo_surface_t* s = cairo_svg_surface_create(tmp.path().c_str(), frame.width, frame.height);
      cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
      cairo_svg_surface_set_document_unit(s, CAIRO_SVG_UNIT_PX);
      write_vector(s, frame, path);
      break;
    }
    case FileFormat::Pdf: {
      cairo_surface_t* s = cairo_pdf_surface_create(tmp.path().c_str(), frame.width, frame.height);
      // A fixed creation date keeps the bytes of the file a function of its content.
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "inkline");
      cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "2000-01-01T00:00:00Z");
      write_vector(s, frame, path);
      break;
    }
    case FileFormat::Png:
      write_png(frame, tmp.path(), path);
      break;
  }
  tmp.commit();
}

}  // namespace inkline
