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

/// Gives a PDF surface the metadata of every inkline PDF: creator "inkline" and a fixed
/// creation date, so that a file's bytes are a function of its content.
void set_pdf_metadata(cairo_surface_t* pdf_surface);

/// The whole file of one frame, in memory: SVG 1.1 in px (Cairo's groups renumbered from
/// "surface1", so the bytes depend only on the frame), PDF (a page of width × height pt), or
/// PNG drawn on white. path names the file in errors (as check_cairo).
std::string encode_frame(const Frame& frame, FileFormat format, const std::string& path);

}  // namespace inkline
