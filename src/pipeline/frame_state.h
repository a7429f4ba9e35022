#pragma once
// What one frame of a sequence hands to the next (docs/design.md, "Frame state"): the only
// state that lives between frames. Stages never keep it; render_frame takes it and returns
// the next one, so every frame is a pure function of its inputs and of this.
#include <cstdint>
#include <optional>
#include <vector>

#include "hatch/place_strokes.h"
#include "particles/particles.h"
#include "stylize/style_frame.h"

namespace inkline {

struct FrameState {
  /// The distance cue's reference D_i (hybrid paper §6.2.3): the cues of the animation's
  /// first frame. None: a still, or a sequence's first frame, which is its own reference.
  std::optional<StyleFrame> first_cues;
  /// Whether the frame is one of a sequence (the only frames that carry phases).
  bool sequence = false;
  /// The silhouette particles of the frame before, with their phases (Bourdev §6), and the
  /// periodic paths it drew, whose dashes' centres the next frame holds
  /// (particles/centre_phase.h): what periodic strokes keep their phase from. Empty for a
  /// sequence's first frame.
  ParticleState particles;
  std::vector<uint32_t> silhouette_edges;  // last frame's silhouette edges (randomized detection's start)
  /// The hatching strokes list of the frame before (pen-and-ink §4), each anchored to the
  /// surface with its seed, length and lifetime: what hatching places again first. Empty for
  /// a sequence's first frame, and when hatching is not carried.
  std::vector<HatchStroke> hatch;
};

}  // namespace inkline
