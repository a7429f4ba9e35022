#pragma once
// Drawing a Frame with Cairo: the one drawing routine under the SVG / PDF / PNG writers.
#include <cairo.h>

#include <cstddef>
#include <string>
#include <vector>

#include "core/frame.h"

namespace inkline {

/// A layer as drawn: its name and kind, and the paths Cairo drew for it (one per stroke of
/// at least 2 points, in order, numbered across the frame from 0). What a writer needs to
/// group the drawing by layer (Cairo cannot name groups itself).
struct DrawnLayer {
  std::string name;
  LayerKind kind = LayerKind::Lines;
  size_t first_path = 0, paths = 0;
};

/// Draws every layer of the frame, in order, onto cr (user units = output px), and returns
/// the layers as drawn.
std::vector<DrawnLayer> draw_frame(cairo_t* cr, const Frame& frame);

}  // namespace inkline
