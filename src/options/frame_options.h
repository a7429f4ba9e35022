#pragma once
// Everything one frame is drawn with besides its geometry and camera: the options of every
// stage, as the scene file and the command line set them (scene/settings.h) and
// render_frame (src/pipeline/) hands them to the stages. Plain data; defaults are the
// papers' values and inkline's measured choices, written in each struct.
#include <glm/glm.hpp>

#include "core/units.h"
#include "options/detect_options.h"
#include "options/hatch_options.h"
#include "options/link_options.h"
#include "options/page_options.h"
#include "options/particle_options.h"
#include "options/plot_options.h"
#include "options/style.h"
#include "options/visibility_options.h"

namespace inkline {

struct FrameOptions {
  DetectOptions detect;        // <lines kinds crease-angle>
  /// IdImage (the paper's method) or Exact (object-space reference, no ID image drawn).
  VisibilityMode visibility_mode = VisibilityMode::IdImage;
  double id_scale = 1.0;       // ID-image resolution / output resolution [1]
  VisibilityOptions visibility;
  ExactVisibilityOptions exact;
  /// Overlap correction + linking of the visible segments into paths (hybrid §5.2–5.3).
  LinkOptions link;
  /// Silhouette particles (Bourdev): in a sequence, periodic strokes keep their phase from
  /// frame to frame (with --linking particles, the particles linked into strokes are the
  /// frame's paths).
  ParticleOptions particles;
  /// How big an output px is on paper (set from --page and --scale by prepare_scene):
  /// what widths and lengths given in mm are converted with [mm / output px].
  double mm_per_px = kDefaultMmPerPx;
  /// The paper and where the image lies on it (resolve_page); no page by default.
  PageOptions page;
  double line_width_px = 1.5;  // pen width of the plain line strokes [output px]
  bool color_paths = false;    // plain line strokes: each path in its own colour (path_colour)
  /// Stylize (hybrid §6): styles per mesh and kind; disabled = the plain line strokes above.
  StyleOptions style;
  /// Pen-and-ink hatching (pen-and-ink paper §3); off unless --hatch or <hatch enabled>.
  HatchOptions hatch;
  /// World direction towards the infinite light of the tone image: the viewer's upper left
  /// seen from the default eye (2.5, −2.5, 1.8). Need not be unit length; never zero.
  glm::dvec3 light_dir{-1.0, -2.0, 2.0};
  /// Plotter mode (--plotter): the finished frame re-laid for a pen plotter (src/plot/).
  PlotOptions plot;
};

}  // namespace inkline
