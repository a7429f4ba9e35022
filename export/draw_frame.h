#pragma once
// Drawing a Frame with Cairo: the one drawing routine under the SVG / PDF / PNG writers.
#include <cairo.h>

#include "core/frame.h"

namespace inkline {

/// Draws every layer of the frame, in order, onto cr (user units = output px).
void draw_frame(cairo_t* cr, const Frame& frame);

}  // namespace inkline
