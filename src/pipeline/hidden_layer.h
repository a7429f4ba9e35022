#pragma once
// The hidden-lines layer of a frame (--hidden): what render_frame adds after the visible
// lines (docs/pipeline.md, "Hidden lines").
#include <vector>

#include "core/camera.h"
#include "core/frame.h"
#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"
#include "options/frame_options.h"
#include "pipeline/stats.h"
#include "raster/id_image.h"
#include "silhouette/detect_edges.h"

namespace inkline {

/// The layer "hidden" (LayerKind::Hidden, every mesh, the kinds opt.detect.kinds): the
/// occluded parts of detected.features and detected.sharp (hidden_segments: the complement
/// of `visible`, the frame's visible segments; for the sharp edges, never drawn visible,
/// exact_visibility's with --visibility exact, none with the ID image: on a closed mesh they
/// are hidden whole), chained and less what lies on `drawn`, the frame's visible paths
/// (hidden_paths), drawn as dashed thin centerlines (hidden_strokes, the mesh's hidden
/// style with widths at opt.mm_per_px). With the ID image (img, else null), only the hidden
/// segments it confirms are kept (confirmed_hidden). Adds
/// ms.hidden and the hidden.* counts to st.
Layer hidden_layer(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt,
                   const DetectedEdges& detected, const std::vector<Segment>& visible,
                   const IdImage* img, const std::vector<Path>& drawn, FrameStats& st);

}  // namespace inkline
