#include "hatch/tone_error.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "core/parallel.h"
#include "core/tolerances.h"
#include "raster/silhouette_image.h"

namespace inkline {
namespace {

// Fewer rows than this to a band are not worth a thread.
constexpr size_t kMinRowsPerBand = 16;

}  // namespace

void pen_coverage(const std::vector<glm::dvec2>& pl, double pen_px, int width, int height,
                  std::vector<float>& cover, std::vector<size_t>& touched) {
  const double half = 0.5 * pen_px, reach = half + 0.5;
  for (size_t k = 0; k < pl.size(); ++k) {
    if (k + 1 == pl.size() && k > 0) break;  // the last point ends the last chord
    const glm::dvec2 a = pl[k], b = pl[k + 1 < pl.size() ? k + 1 : k];
    const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - reach)));
    const int x1 = std::min(width - 1, int(std::floor(std::max(a.x, b.x) + reach)));
    const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - reach)));
    const int y1 = std::min(height - 1, int(std::floor(std::max(a.y, b.y) + reach)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double d = distance_to_segment({x + 0.5, y + 0.5}, a, b);
        const double c = std::min(0.5, d + half) - std::max(-0.5, d - half);
        if (c <= 0.0) continue;
        const size_t i = size_t(y) * size_t(width) + size_t(x);
        if (cover[i] == 0.0f) touched.push_back(i);
        cover[i] = std::max(cover[i], float(std::min(c, 1.0)));
      }
  }
}

std::vector<float> ink_image(const std::vector<Stroke>& strokes, int width, int height) {
  const size_t n = size_t(width) * size_t(height);
  std::vector<float> white(n, 1.0f);  // fraction of white left
  std::vector<float> cover(n, 0.0f);  // coverage by the current stroke
  std::vector<size_t> touched;
  for (const Stroke& s : strokes) {
    if (s.paint != Paint::Stroke || s.points.empty()) continue;
    pen_coverage(stroke_polyline(s, tol::kFlattenCubicChords), s.width, width, height, cover, touched);
    const float ink = float(s.color.a);  // a lighter stroke lays down that share of its ink
    for (size_t i : touched) white[i] *= 1.0f - ink * cover[i], cover[i] = 0.0f;
    touched.clear();
  }
  for (float& v : white) v = 255.0f * (1.0f - v);
  return white;
}

std::vector<float> gaussian_blur(const std::vector<float>& img, int width, int height, double sigma) {
  if (!(sigma > 0.0)) return img;
  const int r = int(std::ceil(3.0 * sigma));
  std::vector<double> k(size_t(2 * r + 1));
  for (int i = -r; i <= r; ++i) k[size_t(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
  // The weights inside the image at each column and each row (the same for every line).
  auto kept_weights = [&](int n) {
    std::vector<double> ws(size_t(n), 0.0);
    for (int x = 0; x < n; ++x)
      for (int i = std::max(-r, -x); i <= std::min(r, n - 1 - x); ++i) ws[size_t(x)] += k[size_t(i + r)];
    return ws;
  };
  const std::vector<double> ws_x = kept_weights(width), ws_y = kept_weights(height);
  const size_t W = size_t(width);
  std::vector<float> tmp(img.size()), out(img.size());
  // Rows, then columns; every pixel on its own, so bands of rows run on the threads. Each
  // pixel's sum runs over the taps in order, a tap at a time for a whole line (so that the
  // compiler vectorizes along the line): the same sums, term for term, as pixel by pixel.
  const Chunks bands = split_work(size_t(height), kMinRowsPerBand);
  run_chunks(bands, [&](size_t band) {
    std::vector<double> s(W);
    for (size_t y = bands.begin(band); y < bands.end(band); ++y) {
      const float* line = img.data() + y * W;
      std::fill(s.begin(), s.end(), 0.0);
      for (int i = -r; i <= r; ++i) {  // pixel x takes line[x + i] where that is inside
        const double w = k[size_t(i + r)];
        const int x0 = std::max(0, -i), x1 = std::min(width, width - i);
        for (int x = x0; x < x1; ++x) s[size_t(x)] += w * line[x + i];
      }
      for (size_t x = 0; x < W; ++x) tmp[y * W + x] = float(s[x] / ws_x[x]);
    }
  });
  run_chunks(bands, [&](size_t band) {
    std::vector<double> s(W);
    for (size_t y = bands.begin(band); y < bands.end(band); ++y) {
      std::fill(s.begin(), s.end(), 0.0);
      const int yi = int(y);
      for (int i = std::max(-r, -yi); i <= std::min(r, height - 1 - yi); ++i) {
        const double w = k[size_t(i + r)];
        const float* line = tmp.data() + size_t(yi + i) * W;
        for (size_t x = 0; x < W; ++x) s[x] += w * line[x];
      }
      for (size_t x = 0; x < W; ++x) out[y * W + x] = float(s[x] / ws_y[y]);
    }
  });
  return out;
}

ToneComparison compare_tone(const std::vector<Stroke>& strokes, const ToneImage& tone, double sigma) {
  ToneComparison c;
  const int w = tone.width, h = tone.height;
  std::vector<float> ill = ink_image(strokes, w, h);
  for (float& v : ill) v = 255.0f - v;
  c.illustration = gaussian_blur(ill, w, h, sigma);
  c.tone = gaussian_blur(std::vector<float>(tone.tone.begin(), tone.tone.end()), w, h, sigma);
  double sum = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < c.tone.size(); ++i)
    if (tone.object[i]) sum += std::abs(double(c.illustration[i]) - double(c.tone[i])), ++count;
  c.error = count ? sum / double(count) : 0.0;
  return c;
}

}  // namespace inkline
