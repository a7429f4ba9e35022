#pragma once
// One frame, stage by stage: detect edges -> ID reference image -> visible segments -> link
// -> stylize -> hatching. Each stage is a pure function of its inputs; the scene's
// renderers (made once per scene, raster/scene_renderers.h) hold what OpenGL has uploaded,
// so that frames of one scene share it.
#include <optional>
#include <vector>

#include "core/camera.h"
#include "core/frame.h"
#include "core/mesh_geometry.h"
#include "core/path.h"
#include "core/segment.h"
#include "hatch/hatch_frame.h"
#include "options/frame_options.h"
#include "pipeline/frame_state.h"
#include "pipeline/stats.h"
#include "raster/id_image.h"
#include "raster/scene_renderers.h"
#include "silhouette/detect_edges.h"

namespace inkline {

struct FrameResult {
  Frame frame;
  std::vector<Segment> segments;
  std::vector<Path> paths;  // the linked segments: one stroke of the "lines" layer each
  FrameStats stats;  // ms.detect, ms.id_image, ms.visibility, counts …
  FrameState state;  // what this frame hands to the next
};

/// Whether a frame drawn with opt and handed state links silhouette particles (Bourdev §6)
/// to carry the phase of periodic strokes: a frame of a sequence, with coherence on and a
/// periodic style. The paths then take their phases from the particles, which hand them on
/// to the next frame.
bool uses_particles(const FrameOptions& opt, const FrameState& state);

/// Whether hatch strokes are carried from frame to frame in a sequence drawn with opt (the
/// strokes list of pen-and-ink §4): hatching with coherence on.
bool carries_hatching(const FrameOptions& opt);

/// Whether a sequence's frames drawn with opt depend on the frames before them (the
/// particles' phases, randomized detection's start): then they must be rendered in order.
bool carries_state(const FrameOptions& opt);

/// Plotter mode (--plotter) on a finished frame: the frame re-laid for a pen plotter
/// (plot_frame), its timings and counts added to st as ms.plot* and counts.plot.* .
void plot_in_place(Frame& frame, const PlotOptions& opt, FrameStats& st);

/// The first part of a frame, everything it draws with the scene's renderers: the feature
/// edges, the ID image (ID-image visibility) and hatching's tone and direction images. It
/// reads nothing the frame before handed on but randomized detection's start (state's
/// silhouette_edges; state.sequence tells a sequence's frame), so that a sequence may draw
/// the next frame's images while this one is finished (pipeline/sequence.h).
struct FrameImages {
  DetectedEdges detected;
  IdImage id_image;                  // empty with exact visibility
  std::optional<HatchImages> hatch;  // when hatching
  FrameStats stats;                  // ms.detect, (detect_check), id_image; detection's counts
};

FrameImages draw_frame_images(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt,
                              SceneRenderers& renderers, int frame_number = 1, const FrameState& state = {});

/// The rest of the frame from its images, drawn with no renderer (so on any thread): the
/// visible segments, linking, strokes, hidden lines, hatching's placement, layers and counts.
/// g, cam, opt, frame_number and state as draw_frame_images had them.
FrameResult finish_frame(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt, FrameImages images,
                         int frame_number = 1, const FrameState& state = {});

/// Renders one frame of g seen by cam (near/far set) with the options opt, drawing with
/// renderers, which must have been made from g for what opt needs (renderer_needs(opt);
/// InternalError otherwise) and hold g as it is now (SceneRenderers::move_to). state: what
/// the previous frame of a sequence handed on (empty for a still). Both parts above, in turn.
FrameResult render_frame(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt,
                         SceneRenderers& renderers, int frame_number = 1,
                         const FrameState& state = {});

}  // namespace inkline
