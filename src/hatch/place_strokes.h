#pragma once
// Tone-matched placement of hatching strokes (pen-and-ink paper §3(3)): centre point by a
// bucket queue on the difference image, end points along the direction image, blur and
// overdraw check, accept or reject, until the largest difference is below the tolerance.
// A pure function of the three images, the options and (optionally) the previous frame's
// stroke list, so that a FrameState can carry strokes from frame to frame (§4).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "options/hatch_options.h"
#include "raster/direction_image.h"
#include "raster/silhouette_image.h"
#include "raster/tone_image.h"

namespace inkline {

/// One entry of the strokes list (§3(3), the fields §4 keeps across frames).
struct HatchStroke {
  glm::dvec2 centre{0.0};          // centre point: the chosen pixel's centre [output px]
  std::vector<glm::dvec2> path;    // search points from real end a to real end b, 1 px apart
  double length = 0.0;             // total distance moved by the search point [px]
  double tone = 255.0;             // tone image at the centre [0–255]
  double blur_half_width = 0.0;    // of the blur profile [px]
  double blur_peak = 0.0;          // darkness of the blur profile on the stroke [0–255]
  uint64_t seed = 0;               // wiggle seed, from the centre point's coordinates
  glm::dvec2 a() const { return path.front(); }
  glm::dvec2 b() const { return path.back(); }
};

struct HatchPlacement {
  std::vector<HatchStroke> strokes;
  std::vector<float> difference;   // final difference image (tone target − blurred strokes)
  std::vector<uint8_t> render;     // render image: the quadratic strokes drawn with the pen, 255 white … 0 black
  double tone_error = 0.0;         // placement's own model: mean |difference| over object pixels [0–255]
                                   // (the figure of merit is compare_tone, hatch/tone_error.h)
  size_t rejected = 0;             // centre points tried and dropped (too short)
  size_t previous_kept = 0;        // strokes of `previous` placed again
};

/// The ink placement credits one stroke with per px of its length: the integral across the
/// stroke of its blur profile, 255 · pen width / min(density, 1) [tone levels · px]. From
/// density 1 up this is the ink the drawn stroke really lays down, so the blurred strokes
/// match the tone; density < 1 credits more (fewer, sparser strokes, a lighter picture).
double stroke_ink(const HatchOptions& opt);

/// The narrowest half-width of the blur profile: blur_black_px, never below the pen width
/// [output px]. (Narrower profiles alias on the pixel grid: on the triceratops, halving it
/// raised tone_error from 25 to 46.)
double min_half_width(const HatchOptions& opt);

/// The wiggle seed of a centre pixel (x, y): a hash of its coordinates (§3(4) footnote 2).
uint64_t hatch_seed(int x, int y);

/// Places strokes on the object pixels of tone so that the blurred strokes match its
/// darkness. previous (may be null): strokes of the last frame, their centres already moved
/// with the object; each is tried first at its centre and kept (with its seed) unless it
/// falls near a placed stroke, off the object, or its length changes by more than
/// opt.max_length_change. All three images must have the same size.
HatchPlacement place_strokes(const ToneImage& tone, const DirectionImage& direction,
                             const SilhouetteImage& lines, const HatchOptions& opt,
                             const std::vector<HatchStroke>* previous = nullptr);

}  // namespace inkline
