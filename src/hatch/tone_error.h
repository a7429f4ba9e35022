#pragma once
// The figure of merit of hatching (issue 5, "tone_error"): how far the final illustration,
// blurred, is from the tone image. Independent of placement's own blur model: the strokes are
// rasterized as drawn (flattened Béziers with their pen width) and both images are blurred
// with one fixed Gaussian.
#include <vector>

#include "core/stroke.h"
#include "core/tolerances.h"
#include "raster/tone_image.h"

namespace inkline {

/// Ink coverage of strokes as drawn, 0 (white) … 255 (black) per pixel, row-major, row 0 at
/// the top. Each Paint::Stroke is flattened (cubics into 16 chords each) and drawn with a
/// round pen of its width: a pixel's coverage by one stroke is the overlap of the pixel's
/// [−½, ½] with the pen's [d − width/2, d + width/2], d = distance from the pixel centre to
/// the centreline (the largest over the stroke's chords); strokes composite as black ink
/// with that alpha, OVER, as export/ draws them. Paint::Fill strokes are ignored.
std::vector<float> ink_image(const std::vector<Stroke>& strokes, int width, int height);

/// Adds the coverage of a round pen of width pen_px drawn along polyline (as ink_image does)
/// to cover, a width × height image of zeros outside the pixels listed in touched: each pixel
/// gets the largest coverage over the chords, in (0, 1], and its index is appended to touched
/// the first time. The caller reads and zeroes those pixels.
void pen_coverage(const std::vector<glm::dvec2>& polyline, double pen_px, int width, int height,
                  std::vector<float>& cover, std::vector<size_t>& touched);

/// Separable Gaussian of standard deviation sigma [px], truncated at 3 sigma; weights falling
/// outside the image are dropped and the rest renormalized. sigma ≤ 0 returns img.
std::vector<float> gaussian_blur(const std::vector<float>& img, int width, int height, double sigma);

struct ToneComparison {
  std::vector<float> illustration;  // blurred (255 − ink) [0–255]
  std::vector<float> tone;          // blurred tone image (background 255) [0–255]
  double error = 0.0;               // mean |illustration − tone| over object pixels [0–255]
};

/// Compares the drawn strokes (e.g. the "hatching" layer) with the tone image: both blurred
/// by the Gaussian of sigma, the mean absolute difference over tone.object pixels.
ToneComparison compare_tone(const std::vector<Stroke>& strokes, const ToneImage& tone,
                            double sigma = tol::kToneErrorBlurSigmaPx);

}  // namespace inkline
