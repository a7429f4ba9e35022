#pragma once
// The Cairo encoding under the writers of one frame (write_frame.h) and of a sequence
// (sequence_file.h): one place for Cairo's status checks, the deterministic PDF metadata and
// the bytes of a frame's file, so that both writers produce the same drawing.
#include <cairo.h>

#include <string>

#include "core/frame.h"
#include "export/write_frame.h"

namespace inkline {

/// Does nothing on success. Throws InputError naming path when Cairo could not write (the
/// file or its folder), InternalError for any other Cairo failure.
void check_cairo(cairo_status_t status, const std::string& path);

/// Gives a PDF surface the metadata of every inkline PDF: creator "inkline", a fixed
/// creation date (so that a file's bytes are a function of its content), and the frame's
/// title and description (Title, Subject).
void set_pdf_metadata(cairo_surface_t* pdf_surface, const Frame& frame);

/// The page a frame is drawn on, as each format sizes it: the paper when the frame has one,
/// else its image (SVG in px, PDF a point per px, as before paper existed).
struct PageBox {
  double width_px = 0.0, height_px = 0.0;  // the page in output px (the SVG's viewBox)
  double width_pt = 0.0, height_pt = 0.0;  // the PDF page [pt]
  double pt_per_px = 1.0;                  // the PDF's drawing scale [pt / output px]
  std::string svg_width, svg_height;       // the SVG's width and height, with their unit
};
PageBox page_box(const Frame& frame);

/// The whole file of one frame, in memory: SVG 1.1 with a top-level Inkscape layer per
/// layer of the frame (drawn by Cairo; the document, its metadata and layers written around
/// Cairo's paths, so the bytes depend only on the frame), PDF (a page of the paper's size,
/// or width × height pt), or PNG drawn on white. path names the file in errors (as
/// check_cairo).
std::string encode_frame(const Frame& frame, FileFormat format, const std::string& path);

}  // namespace inkline
