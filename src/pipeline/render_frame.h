#pragma once
// One frame, stage by stage: detect edges -> ID reference image -> visible segments ->
// strokes. Each stage is a pure function of its inputs; the IdRenderer holds the uploaded
// faces so that frames of one scene share them.
#include <vector>

#include "core/camera.h"
#include "core/frame.h"
#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"
#include "hatch/hatch_frame.h"
#include "link/link_options.h"
#include "pipeline/stats.h"
#include "raster/id_image.h"
#include "silhouette/detect_edges.h"
#include "stylize/style.h"
#include "visibility/visible_segments.h"
#include "visibility/exact_visibility.h"

namespace inkline {

struct FrameOptions {
  DetectOptions detect;
  VisibilityOptions visibility;
  double id_scale = 1.0;       // ID-image resolution / output resolution
  double line_width_px = 1.5;  // pen width of the plain line strokes [output px]
  bool color_paths = false;    // plain line strokes: each path in its own colour (path_colour)
  /// IdImage (the paper's method) or Exact (object-space reference, no ID image drawn).
  VisibilityMode visibility_mode = VisibilityMode::IdImage;
  ExactVisibilityOptions exact;
  /// Stylize (hybrid §6): styles per mesh and kind; disabled = the plain line strokes above.
  StyleOptions style;
  /// Overlap correction + linking of the visible segments into paths (hybrid §5.2–5.3).
  LinkOptions link;
  /// Pen-and-ink hatching (pen-and-ink paper §3); off unless --hatch.
  HatchOptions hatch;
};

struct FrameResult {
  Frame frame;
  std::vector<Segment> segments;
  std::vector<Path> paths;  // the linked segments: one stroke of the "lines" layer each
  FrameStats stats;  // ms.detect, ms.id_image, ms.visibility, counts …
  std::vector<HatchStroke> hatch_strokes;  // the hatching strokes list (for a FrameState)
};

/// Renders one frame of g seen by cam (near/far set). The IdRenderer must have been made
/// from g. hatch (may be null): the tone / direction renderer made from g, kept across frames;
/// when null and opt.hatch.enabled, one is made for this frame.
FrameResult render_frame(const MeshGeometry& g, IdRenderer& ids, const Camera& cam,
                         const FrameOptions& opt, int frame_number = 1,
                         HatchRenderer* hatch = nullptr);

}  // namespace inkline
