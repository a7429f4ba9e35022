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
  double reach_a = 0.0;            // length of the path from the centre to a [px]
  double reach_b = 0.0;            // and to b
  double tone = 255.0;             // tone image at the centre [0–255]
  double blur_half_width = 0.0;    // of the blur profile [px]
  double blur_peak = 0.0;          // darkness of the blur profile on the stroke [0–255]
  uint64_t seed = 0;               // wiggle seed, from the centre point's coordinates
  // Across the frames of an animation (pen-and-ink §4; hatch/carry_strokes.h):
  long face = -1;                  // the face the centre lies on (index), −1: not anchored
  glm::dvec3 bary{0.0};            // the centre's barycentric coordinates on that face
  int age = 0;                     // frames it was drawn before this one
  int frames_left = 0;             // its lifetime: frames it will still be drawn after this one
  double fade = 1.0;               // the paper's tone value: 1 drawn in full, less when born or dying
  double moved_px = 0.0;           // how far the surface moved its centre since the frame before [px], 0 when born
  glm::dvec2 a() const { return path.front(); }
  glm::dvec2 b() const { return path.back(); }
};

/// What became of the previous frame's strokes (pen-and-ink §4 i–v): kept, or dropped and why.
struct CarryCounts {
  size_t kept = 0;         // placed again
  size_t off_surface = 0;  // its surface point left the image or the object, or fell on a line
  size_t hidden = 0;       // its surface point went behind another part of the surface
  size_t lifetime = 0;     // its lifetime ran out
  size_t crowded = 0;      // too near a stroke placed before it (§3(3)'s nearness rule)
  size_t tone = 0;         // the tone at its centre is met already (lighter now, or strokes before it)
  size_t overdraw = 0;     // the overdraw check left it too short
  size_t length = 0;       // its length changed by more than max_length_change
  size_t dropped() const { return off_surface + hidden + lifetime + crowded + tone + overdraw + length; }
};

struct HatchPlacement {
  std::vector<HatchStroke> strokes;
  std::vector<float> difference;   // final difference image (tone target − blurred strokes)
  std::vector<uint8_t> render;     // render image: the quadratic strokes drawn with the pen, 255 white … 0 black
  double tone_error = 0.0;         // placement's own model: mean |difference| over object pixels [0–255]
                                   // (the figure of merit is compare_tone, hatch/tone_error.h)
  size_t rejected = 0;             // centre points tried and dropped (too short)
  CarryCounts carry;               // what became of the strokes of `previous` (kept: placed again, first)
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
/// with the object (move_strokes); each is tried first, in order, at its centre (not snapped
/// to the pixel) and kept, with its seed, surface anchor, lifetime and motion, unless it falls near a
/// placed stroke, off the object or on a line, fails the overdraw check, or its length changes
/// by more than opt.max_length_change of the last frame's. With previous, each stroke placed
/// also gets its lifetime and the paper's tone value (`fade`, stroke_fade): a carried one from
/// its age and lifetime, a new one is born (age 0, its lifetime from its seed), or drawn in
/// full when first_frame (a sequence's first frame: nothing to fade in from). Placement
/// credits each stroke with the share of its ink that its tone value leaves it (all of it
/// under opt.fade Off), so that strokes drawn thinner or lighter as they are born or die do not
/// leave the frame lighter than its tone. All three images must have the same size.
HatchPlacement place_strokes(const ToneImage& tone, const DirectionImage& direction,
                             const SilhouetteImage& lines, const HatchOptions& opt,
                             const std::vector<HatchStroke>* previous = nullptr, bool first_frame = false);

}  // namespace inkline
