#pragma once
// The stylize stage (hybrid paper §6): linked image-space paths -> artistic strokes, either
// filled outline polygons of variable width or constant-width centerlines.
#include <vector>

#include "core/path.h"
#include "core/stroke.h"
#include "options/style.h"
#include "stylize/style_frame.h"

namespace inkline {

/// Turns every path into strokes with the style of its mesh and kind
/// (opt.style_for(path.mesh, path.kind)), in path order. frame: this frame's cues; first:
/// the cues of the sequence's first frame, the distance cue's reference D_i (a still is its
/// own first frame). A path with fewer than 2 distinct points makes no stroke; a fade or
/// texture cuts one path into several strokes (bands). Deterministic: random choices are
/// seeded from each path's first point.
std::vector<Stroke> stylize_paths(const std::vector<Path>& paths, const StyleFrame& frame,
                                  const StyleFrame& first, const StyleOptions& opt);

/// One path with one style, appended to out. cue, first_cue (the mesh's in the first frame)
/// may be null (no depth or distance cue). clean: outline polygons made simple
/// (clean_outline()).
void stylize_path(const Path& path, const Style& style, const MeshCue* cue,
                  const MeshCue* first_cue, bool clean, std::vector<Stroke>& out);

/// The wiggle offsets (d, w) at arc length s of a stroke seeded with seed: from the
/// style's pattern when it has one (linear between samples, periodic), else the procedural
/// default (three seeded harmonics of the period). |d|, |w| <= 1.
glm::dvec2 wiggle_at(const Style& style, uint64_t seed, double s, double period_px);

/// The seed of a stroke: a hash of its first point (quantized to 1/64 px).
uint64_t stroke_seed(glm::dvec2 first_point);

}  // namespace inkline
