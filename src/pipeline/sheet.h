#pragma once
// A sheet of standard views (--sheet): the front, top, right and iso views of the scene
// rendered each in its quarter of the page and put together as one frame.
#include <vector>

#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"

namespace inkline {

/// Renders every view of prepared.sheet with opt and puts them together: each view's strokes
/// moved to its quarter, its layers named after it ("front silhouette", …) in the order of
/// the views, the frame width × height px. Stats: each view's timings and counts under its
/// name ("front.detect", "front.paths"). With --plotter, the sheet is plotted whole (a layer
/// per pen, its paths ordered across the views), counted as plot.* .
FrameResult render_sheet(const PreparedScene& prepared, const FrameOptions& opt, SceneRenderers& renderers,
                         int width, int height, int frame_number = 1);

}  // namespace inkline
