#include "hatch/final_strokes.h"

#include <cmath>

#include "core/random.h"
#include "core/tolerances.h"

namespace inkline {
namespace {

glm::dvec2 at_fraction(const std::vector<glm::dvec2>& path, double f) {
  const double x = f * double(path.size() - 1);
  const size_t k = std::min(size_t(x), path.size() - 2);
  return path[k] + (path[k + 1] - path[k]) * (x - double(k));
}

// Whether the flattened curve stays off line pixels and on the object.
bool clear(const std::vector<glm::dvec2>& cubic_chain, const SilhouetteImage& lines, const ToneImage& tone) {
  Stroke s;
  s.points = cubic_chain;
  s.cubic = true;
  const std::vector<glm::dvec2> pl = stroke_polyline(s, tol::kFlattenCubicChords);
  for (size_t i = 1; i < pl.size(); ++i)
    if (!for_each_supercover_pixel(pl[i - 1], pl[i], lines.width, lines.height, [&](int x, int y) {
          return !lines.at(x, y) && tone.on_object(x, y);
        }))
      return false;
  return true;
}

}  // namespace

std::vector<glm::dvec2> fit_cubic(const std::vector<glm::dvec2>& path) {
  const glm::dvec2 p0 = path.front(), p3 = path.back();
  if (path.size() < 3) return {p0, p0 + (p3 - p0) / 3.0, p0 + (p3 - p0) * (2.0 / 3.0), p3};
  // B(1/3) = (8 p0 + 12 c0 + 6 c1 + p3) / 27 = q1,  B(2/3) = (p0 + 6 c0 + 12 c1 + 8 p3) / 27 = q2.
  const glm::dvec2 q1 = at_fraction(path, 1.0 / 3.0), q2 = at_fraction(path, 2.0 / 3.0);
  const glm::dvec2 r1 = 27.0 * q1 - 8.0 * p0 - p3, r2 = 27.0 * q2 - p0 - 8.0 * p3;
  return {p0, (2.0 * r1 - r2) / 18.0, (2.0 * r2 - r1) / 18.0, p3};
}

Layer final_strokes(const std::vector<HatchStroke>& strokes, const SilhouetteImage& lines,
                    const ToneImage& tone, const HatchOptions& opt) {
  Layer layer = make_layer(LayerKind::Hatching, "hatching");
  layer.strokes.reserve(strokes.size());
  for (const HatchStroke& h : strokes) {
    if (h.path.size() < 2) continue;
    Stroke st;
    st.cubic = true;
    st.paint = Paint::Stroke;
    st.width = opt.pen_width_px;
    if (h.fade < 1.0 && opt.fade == HatchFade::Width) st.width *= h.fade;  // born or dying (§4)
    if (h.fade < 1.0 && opt.fade == HatchFade::Opacity) st.color.a *= h.fade;
    const std::vector<glm::dvec2> plain = fit_cubic(h.path);
    std::vector<glm::dvec2> wiggled = plain;
    SplitMix64 rng(h.seed);
    for (int k = 1; k <= 2; ++k) {
      // Drawn in this order (y, then x) on purpose: the files written before this was
      // spelled out had GCC's right-to-left order of the constructor's arguments.
      const double dy = rng.uniform_pm1();
      const double dx = rng.uniform_pm1();
      wiggled[size_t(k)] += opt.wiggle_px * glm::dvec2(dx, dy);
    }
    if (clear(wiggled, lines, tone)) {
      st.points = std::move(wiggled);
    } else if (clear(plain, lines, tone)) {
      st.points = plain;
    } else {  // the search path itself: every step was checked when it was made
      st.points.push_back(h.path[0]);
      for (size_t i = 1; i < h.path.size(); ++i) {
        const glm::dvec2 a = h.path[i - 1], b = h.path[i];
        st.points.insert(st.points.end(), {a + (b - a) / 3.0, a + (b - a) * (2.0 / 3.0), b});
      }
    }
    layer.strokes.push_back(std::move(st));
  }
  return layer;
}

}  // namespace inkline
