#pragma once
// One frame, stage by stage: detect edges -> ID reference image -> visible segments ->
// strokes. Each stage is a pure function of its inputs; the IdRenderer holds the uploaded
// faces so that frames of one scene share them.
#include <vector>

#include "core/camera.h"
#include "core/frame.h"
#include "core/mesh_geometry.h"
#include "core/segment.h"
#include "pipeline/stats.h"
#include "raster/id_image.h"
#include "silhouette/detect_edges.h"
#include "visibility/visible_segments.h"

namespace inkline {

struct FrameOptions {
  DetectOptions detect;
  VisibilityOptions visibility;
  double id_scale = 1.0;       // ID-image resolution / output resolution
  double line_width_px = 1.5;  // pen width of the plain line strokes [output px]
};

struct FrameResult {
  Frame frame;
  std::vector<Segment> segments;
  FrameStats stats;  // ms.detect, ms.id_image, ms.visibility, counts …
};

/// Renders one frame of g seen by cam (near/far set). The IdRenderer must have been made
/// from g.
FrameResult render_frame(const MeshGeometry& g, IdRenderer& ids, const Camera& cam,
                         const FrameOptions& opt, int frame_number = 1);

}  // namespace inkline
