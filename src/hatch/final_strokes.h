#pragma once
// The strokes list drawn as the final illustration (pen-and-ink paper §3(4)): one cubic
// Bézier per stroke, its inner control points displaced by a wiggle seeded from the centre
// point, so the same stroke wiggles the same way in every frame.
#include <vector>

#include "core/frame.h"
#include "options/hatch_options.h"
#include "hatch/place_strokes.h"
#include "raster/silhouette_image.h"
#include "raster/tone_image.h"

namespace inkline {

/// The unwiggled cubic of a stroke path: ends at the path's ends, passing through the path
/// points at 1/3 and 2/3 of its length. Returns p0 c0 c1 p1.
std::vector<glm::dvec2> fit_cubic(const std::vector<glm::dvec2>& path);

/// The "hatching" layer: a cubic Bézier (Stroke::cubic, Paint::Stroke, black, pen width
/// opt.pen_width_px) per stroke; a stroke with fade < 1 (born or dying, §4) is drawn thinner
/// or lighter by that factor as opt.fade says. A wiggled curve that would touch a silhouette / crease pixel
/// or the background is drawn unwiggled, and if that touches too, as the stroke's own path
/// (a chain of straight cubics), which never does.
Layer final_strokes(const std::vector<HatchStroke>& strokes, const SilhouetteImage& lines,
                    const ToneImage& tone, const HatchOptions& opt);

}  // namespace inkline
