#include "stylize/stylize_paths.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>

#include "core/math.h"
#include "core/random.h"
#include "core/tolerances.h"
#include "stylize/clean_outline.h"
#include "stylize/stroke_ops.h"

namespace inkline {
namespace {

/// Fewest vertices of an extension taper (a round cap needs a few).
constexpr int kMinExtensionVertices = 4;

double lerp_periodic(const std::vector<double>& v, double x) {  // x in samples
  const double n = double(v.size());
  x = x - std::floor(x / n) * n;
  const size_t i = size_t(x) % v.size();
  const double t = x - std::floor(x);
  return v[i] * (1.0 - t) + v[(i + 1) % v.size()] * t;
}

double sample_profile(const std::vector<double>& v, double t) {  // t in [0, 1], clamped ends
  if (v.empty()) return 1.0;
  if (v.size() == 1) return v[0];
  const double x = std::clamp(t, 0.0, 1.0) * double(v.size() - 1);
  const size_t i = std::min(size_t(x), v.size() - 2);
  const double f = x - double(i);
  return v[i] * (1.0 - f) + v[i + 1] * f;
}

// Uniform Catmull-Rom through the points, as a Bézier chain p0 c0 c1 p1 … (Stroke::cubic).
std::vector<glm::dvec2> catmull_rom(const std::vector<glm::dvec2>& q, bool closed) {
  const size_t m = q.size();
  auto at = [&](ptrdiff_t i) {
    if (closed) return q[size_t((i % ptrdiff_t(m) + ptrdiff_t(m)) % ptrdiff_t(m))];
    return q[size_t(std::clamp<ptrdiff_t>(i, 0, ptrdiff_t(m) - 1))];
  };
  std::vector<glm::dvec2> out{q[0]};
  const size_t segments = closed ? m : m - 1;
  for (size_t i = 0; i < segments; ++i) {
    const ptrdiff_t k = ptrdiff_t(i);
    out.push_back(at(k) + (at(k + 1) - at(k - 1)) / 6.0);
    out.push_back(at(k + 1) - (at(k + 2) - at(k)) / 6.0);
    out.push_back(at(k + 1));
  }
  return out;
}

// Band boundaries: inserts a vertex (the point, and the attribute lerped when attr is not
// empty) at each arc length L k / B, returning the index where each band starts (B + 1
// entries, the last = the end).
template <typename A>
std::vector<size_t> split_bands(std::vector<glm::dvec2>& p, std::vector<A>& attr, int bands) {
  const bool has_attr = !attr.empty();
  const std::vector<double> s = arc_lengths(p);
  const double total = s.back();
  std::vector<glm::dvec2> np{p[0]};
  std::vector<A> na;
  if (has_attr) na.push_back(attr[0]);
  std::vector<size_t> starts{0};
  int k = 1;
  for (size_t i = 1; i < p.size(); ++i) {
    for (; k < bands && total * k / bands < s[i]; ++k) {
      const double t = (total * k / bands - s[i - 1]) / (s[i] - s[i - 1]);
      if (t > 0.0) {
        np.push_back(p[i - 1] + (p[i] - p[i - 1]) * t);
        if (has_attr) na.push_back(attr[i - 1] + (attr[i] - attr[i - 1]) * t);
      }
      starts.push_back(np.size() - 1);
    }
    np.push_back(p[i]);
    if (has_attr) na.push_back(attr[i]);
  }
  for (; k < bands; ++k) starts.push_back(np.size() - 1);
  starts.push_back(np.size() - 1);
  p = std::move(np);
  if (has_attr) attr = std::move(na);
  return starts;
}

// The phase at each arc length s of a line whose shape is the path's (resampled, repeated
// points dropped): the path's own phases, linear in arc length between its points.
std::vector<double> path_phase_at(const Path& path, const std::vector<double>& s) {
  std::vector<glm::dvec2> q = path.points;
  if (path.closed) q.push_back(q[0]);
  const std::vector<double> sq = arc_lengths(q);
  std::vector<double> out(s.size());
  size_t j = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    while (j + 2 < sq.size() && sq[j + 1] < s[i]) ++j;
    const double len = sq[j + 1] - sq[j];
    const double f = len > 0.0 ? std::clamp((s[i] - sq[j]) / len, 0.0, 1.0) : 0.0;
    out[i] = path.phase[j] + (path.phase[j + 1] - path.phase[j]) * f;
  }
  return out;
}

// Inserts a vertex (the point, and the attribute when attr is not empty) wherever the phase
// crosses k × period + o for a whole k and an o of offsets, keeping phi in step with p, and
// returns the indices of the vertices inserted, in order. phi increases along p.
template <typename A>
std::vector<size_t> cut_at_phases(std::vector<glm::dvec2>& p, std::vector<A>& attr, std::vector<double>& phi,
                                  double period, std::initializer_list<double> offsets) {
  const bool has_attr = !attr.empty();
  std::vector<glm::dvec2> np{p[0]};
  std::vector<A> na;
  if (has_attr) na.push_back(attr[0]);
  std::vector<double> nphi{phi[0]};
  std::vector<size_t> cuts;
  double lowest = 0.0;
  for (double o : offsets) lowest = std::min(lowest, o);
  for (size_t i = 1; i < p.size(); ++i) {
    const double a = phi[i - 1], b = phi[i];
    if (b > a)  // the cuts strictly inside (a, b), in order
      for (double k = std::floor(a / period); k * period + lowest < b; k += 1.0)
        for (double o : offsets) {
          const double x = k * period + o;
          if (!(x > a && x < b)) continue;
          const double t = (x - a) / (b - a);
          np.push_back(p[i - 1] + (p[i] - p[i - 1]) * t);
          if (has_attr) na.push_back(attr[i - 1] + (attr[i] - attr[i - 1]) * t);
          nphi.push_back(x);
          cuts.push_back(np.size() - 1);
        }
    np.push_back(p[i]);
    if (has_attr) na.push_back(attr[i]);
    nphi.push_back(b);
  }
  p = std::move(np);
  phi = std::move(nphi);
  if (has_attr) attr = std::move(na);
  return cuts;
}

// Dashes: cuts the line where a dash begins or ends and returns the [first, last] vertex
// ranges that are on. A dash is centred on each multiple of the period (phases within
// ± on × period / 2 of it), so that the pattern reads the same both ways along a line (the
// particles' phases are read either way, particles/path_phase.h).
template <typename A>
std::vector<std::pair<size_t, size_t>> split_dashes(std::vector<glm::dvec2>& p, std::vector<A>& attr,
                                                    std::vector<double>& phi, double period, double on) {
  const double half_on = on * period * 0.5;
  cut_at_phases(p, attr, phi, period, {-half_on, half_on});
  auto is_on = [&](double a, double b) {  // the piece between phases a < b
    const double m = (a + b) * 0.5 + half_on;
    return m - std::floor(m / period) * period < 2.0 * half_on;
  };
  std::vector<std::pair<size_t, size_t>> pieces;
  for (size_t i = 1; i < p.size(); ++i) {
    if (!(phi[i] > phi[i - 1]) || !is_on(phi[i - 1], phi[i])) continue;
    if (!pieces.empty() && pieces.back().second == i - 1) pieces.back().second = i;
    else pieces.emplace_back(i - 1, i);
  }
  return pieces;
}

// The dash array of a line whose every dash runs at the pattern's own pace (each on-part as
// long in arc length as in phase; the gaps may differ, PhaseCarry::Centres): every dash and
// gap listed, so that the file holds where each dash is. sp: arc length at each vertex, phi
// the phase there (increasing; a closed line's last vertex is its first again). Returns the
// array and its offset, or nothing when an on-part is stretched or no dash meets the line.
struct DashArray {
  std::vector<double> dash;  // on, off, on, … [output px]
  double offset = 0.0;       // [output px]
};
std::optional<DashArray> listed_dashes(const std::vector<double>& sp, const std::vector<double>& phi,
                                          double period, double on, bool closed) {
  const double L = sp.back(), h = on * period * 0.5, P = period;
  const double phi0 = phi.front(), phi1 = phi.back(), turn = phi1 - phi0;
  if (!(L > 0.0) || !(turn > 0.0)) return std::nullopt;
  // Arc length at phase x: inside, along the line; outside, at the pattern's pace (a closed
  // line: round the ring).
  auto arc_at = [&](double x) {
    double laps = 0.0;
    if (closed) {
      laps = std::floor((x - phi0) / turn);
      x -= laps * turn;
    } else if (x <= phi0) {
      return x - phi0;
    } else if (x >= phi1) {
      return L + (x - phi1);
    }
    const size_t j = size_t(std::upper_bound(phi.begin(), phi.end(), x) - phi.begin());
    const size_t i = std::clamp<size_t>(j, 1, phi.size() - 1);
    const double f = (x - phi[i - 1]) / (phi[i] - phi[i - 1]);
    return laps * L + sp[i - 1] + (sp[i] - sp[i - 1]) * std::clamp(f, 0.0, 1.0);
  };
  const double pace_tol = tol::kSamePhasePx * std::max(1.0, L);
  std::vector<double> centres;
  const double first = closed ? std::ceil(phi0 / P) : std::ceil((phi0 - h) / P);
  for (double k = first; closed ? k * P < phi0 + turn : k * P <= phi1 + h; k += 1.0) {
    // The part of the on-interval the line holds must run at the pattern's pace.
    const double lo = closed ? k * P - h : std::max(k * P - h, phi0);
    const double hi = closed ? k * P + h : std::min(k * P + h, phi1);
    if (!(hi > lo)) continue;
    if (std::abs((arc_at(hi) - arc_at(lo)) - (hi - lo)) > pace_tol) return std::nullopt;
    centres.push_back(lo > k * P - h ? arc_at(hi) - h : arc_at(lo) + h);
  }
  if (centres.empty()) return std::nullopt;
  DashArray out;
  for (size_t i = 0; i < centres.size(); ++i) {
    const double next = i + 1 < centres.size() ? centres[i + 1] : closed ? centres[0] + L : L + P + 2.0 * h;
    out.dash.push_back(2.0 * h);
    out.dash.push_back(std::max(0.0, next - centres[i] - 2.0 * h));
  }
  double total = 0.0;
  for (double v : out.dash) total += v;
  out.offset = h - centres[0];  // the pattern begins at the first dash's start
  out.offset -= std::floor(out.offset / total) * total;
  return out;
}

// Bands of a repeating texture: cuts the line at every multiple of step of the phase and
// returns the index where each band starts (the last entry the end), as split_bands does.
template <typename A>
std::vector<size_t> split_phase_bands(std::vector<glm::dvec2>& p, std::vector<A>& attr,
                                      std::vector<double>& phi, double step) {
  std::vector<size_t> starts{0};
  for (size_t c : cut_at_phases(p, attr, phi, step, {0.0})) starts.push_back(c);
  starts.push_back(p.size() - 1);
  return starts;
}

/// The wiggle's seed in a coherent sequence: one for every stroke, so that the pattern
/// depends on the phase the particles carry and not on where a stroke starts.
constexpr uint64_t kCoherentPatternSeed = 0x9e3779b97f4a7c15ull;

}  // namespace

uint64_t stroke_seed(glm::dvec2 p) {
  SplitMix64 rng(uint64_t(std::llround(p.x / tol::kSeedQuantumPx)) * 0x100000001b3ull ^
                 uint64_t(std::llround(p.y / tol::kSeedQuantumPx)));
  rng.next();
  return rng.next();
}

glm::dvec2 wiggle_at(const Style& style, uint64_t seed, double s, double period_px) {
  SplitMix64 rng(seed);
  const double phase0 = rng.uniform01();  // a stroke's own place in the pattern
  const double phi = s / period_px + phase0;
  if (!style.wiggle_pattern.empty()) {
    std::vector<double> d, w;
    d.reserve(style.wiggle_pattern.size());
    w.reserve(style.wiggle_pattern.size());
    for (auto v : style.wiggle_pattern) d.push_back(v.x), w.push_back(v.y);
    const double x = phi * double(d.size());
    return {lerp_periodic(d, x), lerp_periodic(w, x)};
  }
  // Three harmonics with seeded amplitudes and phases, normalized so that |d|, |w| <= 1.
  glm::dvec2 sum(0.0), norm(0.0);
  for (int k = 1; k <= 3; ++k) {
    const double ad = (0.4 + 0.6 * rng.uniform01()) / k, aw = (0.4 + 0.6 * rng.uniform01()) / k;
    const double pd = 2.0 * kPi * rng.uniform01();
    const double pw = 2.0 * kPi * rng.uniform01();
    const double arg = 2.0 * kPi * k * phi;
    sum += glm::dvec2(ad * std::sin(arg + pd), aw * std::sin(arg + pw));
    norm += glm::dvec2(ad, aw);
  }
  return sum / norm;
}

void stylize_path(const Path& path, const Style& style, const MeshCue* cue,
                  const MeshCue* first_cue, bool clean, std::vector<Stroke>& out) {
  // Zero-length segments dropped; fewer than 2 distinct points make no stroke.
  StrokeLine line = drop_repeated_points({path.points, path.depth}, path.closed);
  if (line.points.size() < 2) return;
  const bool closed = path.closed && line.points.size() >= 3;
  if (closed) {  // walk the whole ring: the first point repeated at the end
    line.points.push_back(line.points[0]);
    line.depth.push_back(line.depth[0]);
  }
  if (style.needs_resampling()) line = resample(line, style.max_spacing_px);
  std::vector<glm::dvec2>& p = line.points;
  const size_t n = p.size();
  const std::vector<double> s = arc_lengths(p);
  const double length = s.back();

  // The ring without its repeated point, for wrap-around normals and ribs.
  auto ring = [&](const std::vector<glm::dvec2>& v) {
    return closed ? std::vector<glm::dvec2>(v.begin(), v.end() - 1) : v;
  };
  auto unring = [&](std::vector<glm::dvec2> v) {
    if (closed) v.push_back(v[0]);
    return v;
  };

  // Wiggle: move along the vertex normals, vary the width.
  // The pattern's phase at each point: the particles' (a coherent sequence), else the arc
  // length from a place in the pattern seeded by the stroke's first point.
  const bool coherent = !path.phase.empty();
  const double pattern_period = style.pattern_period_px();
  std::vector<double> phi;
  if (coherent) {
    phi = path_phase_at(path, s);
  } else if (pattern_period > 0.0) {
    SplitMix64 rng(stroke_seed(path.points[0]));
    const double start = pattern_period * rng.uniform01();
    phi.resize(n);
    for (size_t i = 0; i < n; ++i) phi[i] = start + s[i];
  }

  std::vector<double> wiggle_w(n, 1.0);
  const bool wiggles = style.wiggles();
  if (wiggles && style.wiggle_period_px > 0.0) {
    double period = style.wiggle_period_px;
    if (closed && !coherent) period = length / std::max(1.0, std::round(length / period));  // seamless ring
    const uint64_t seed = coherent ? kCoherentPatternSeed : stroke_seed(path.points[0]);
    const std::vector<glm::dvec2> normals = unring(vertex_normals(ring(p), closed));
    for (size_t i = 0; i < n; ++i) {
      const glm::dvec2 dw = wiggle_at(style, seed, coherent ? phi[i] : s[i], period);
      p[i] += normals[i] * (style.wiggle_amplitude_px * dw.x);
      wiggle_w[i] = std::max(0.0, 1.0 + style.wiggle_width * dw.y);
    }
    if (closed) p[n - 1] = p[0];
  }

  // Widths: nominal × distance cue × depth cue × flare × inside taper × wiggle.
  const double distance = style.distance_cue && cue && first_cue
                              ? distance_cue_factor(cue->px_per_unit, first_cue->px_per_unit)
                              : 1.0;
  std::vector<double> width(n);
  double depth_sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double dc = cue && style.depth_cue > 0.0
                          ? depth_cue_factor(style.depth_cue, line.depth[i], cue->z_min, cue->z_max)
                          : 1.0;
    depth_sum += dc;
    double f = dc * flare_factor(style.flare, i, n);
    if (style.taper == TaperMode::Inside)
      f *= taper_inside_factor(std::min(s[i], length - s[i]), style.taper_length_px);
    width[i] = style.width_px * distance * f * wiggle_w[i];
  }

  // Extension taper: rounded ends beyond the endpoints, along the end segments.
  if (style.taper == TaperMode::Extend && !closed && style.taper_length_px > 0.0) {
    const double ext = style.taper_length_px;
    const int k = std::max(kMinExtensionVertices,
                           int(std::ceil(ext / std::max(style.max_spacing_px, tol::kMinStyleLengthPx))));
    const glm::dvec2 d0 = glm::normalize(p[1] - p[0]), d1 = glm::normalize(p[n - 1] - p[n - 2]);
    std::vector<glm::dvec2> np;
    std::vector<double> nw;
    std::vector<double> nphi;
    for (int j = k; j >= 1; --j) {
      const double e = ext * j / k;
      np.push_back(p[0] - d0 * e);
      nw.push_back(width[0] * taper_extend_factor(e, ext));
      if (!phi.empty()) nphi.push_back(phi[0] - e);
    }
    np.insert(np.end(), p.begin(), p.end());
    nw.insert(nw.end(), width.begin(), width.end());
    nphi.insert(nphi.end(), phi.begin(), phi.end());
    for (int j = 1; j <= k; ++j) {
      const double e = ext * j / k;
      np.push_back(p[n - 1] + d1 * e);
      nw.push_back(width[n - 1] * taper_extend_factor(e, ext));
      if (!phi.empty()) nphi.push_back(phi[n - 1] + e);
    }
    p = std::move(np);
    width = std::move(nw);
    if (!phi.empty()) phi = std::move(nphi);
  }

  const double total = arc_lengths(p).back();
  const int bands = style.has_bands()
                        ? std::clamp(int(std::ceil(total / std::max(style.min_band_px, tol::kMinStyleLengthPx))), 1,
                                     std::max(1, style.max_bands))
                        : 1;
  // A repeating texture: bands of fixed phase, a period cut into as many as min_band_px allows.
  const bool texture_repeats = style.texture_period_px > 0.0 && !style.texture_alpha.empty() && !phi.empty();
  const double texture_step =
      texture_repeats ? style.texture_period_px /
                            std::clamp(std::floor(style.texture_period_px / std::max(style.min_band_px, tol::kMinStyleLengthPx)),
                                       1.0, double(std::max(1, style.max_bands)))
                      : 0.0;
  // Per band: where its middle lies (fraction of the length) and the phase there.
  std::vector<double> band_t, band_phase;
  const bool banded = bands > 1 || texture_repeats;
  auto band_alpha = [&](int b) {
    if (texture_repeats) {
      const double P = style.texture_period_px;
      const double ph = band_phase[size_t(b)] - std::floor(band_phase[size_t(b)] / P) * P;
      return style.color.a * (1.0 - style.alpha_fade * band_t[size_t(b)]) * sample_profile(style.texture_alpha, ph / P);
    }
    const double t = (b + 0.5) / bands;
    return style.color.a * (1.0 - style.alpha_fade * t) * sample_profile(style.texture_alpha, t);
  };
  // Splits p (and attr) into the bands, returning where each starts (the last: the end).
  auto cut_bands = [&](auto& attr) {
    std::vector<size_t> starts{0, p.size() - 1};
    if (texture_repeats) {
      starts = split_phase_bands(p, attr, phi, texture_step);
      const std::vector<double> sp = arc_lengths(p);
      for (size_t k = 0; k + 1 < starts.size(); ++k) {
        band_phase.push_back((phi[starts[k]] + phi[starts[k + 1]]) * 0.5);
        band_t.push_back(sp.back() > 0.0 ? (sp[starts[k]] + sp[starts[k + 1]]) * 0.5 / sp.back() : 0.0);
      }
    } else if (bands > 1) {
      starts = split_bands(p, attr, bands);
    }
    return starts;
  };

  Stroke proto;
  proto.color = style.color;
  proto.kind = path.kind;
  proto.mesh = path.mesh;

  if (style.mode == StrokeMode::Centerline) {
    // A constant pen: the nominal width × distance cue × the stroke's mean depth cue.
    proto.paint = Paint::Stroke;
    proto.width = style.width_px * distance * depth_sum / double(n);
    const bool smooth = wiggles;  // a wiggled line is drawn as a smooth Bézier chain
    std::vector<double> none;
    // Dashes as one stroke with a dash array, so that the file holds where each is: of one
    // period along the whole stroke, its phase the dash offset (a dash centred on each
    // multiple of the period); or at the pattern's pace with uneven gaps (PhaseCarry::Centres),
    // every dash and gap listed.
    if (style.dash_period_px > 0.0 && !smooth && !banded) {
      const double P = style.dash_period_px;
      const std::vector<double> sp = arc_lengths(p);
      bool uniform = true;
      for (size_t i = 0; i < p.size() && uniform; ++i) uniform = std::abs((phi[i] - phi[0]) - sp[i]) <= tol::kSamePhasePx;
      std::optional<DashArray> dashes;
      if (uniform) {
        const double on = style.dash_on * P, start = phi[0] + on * 0.5;
        dashes = DashArray{{on, P - on}, start - std::floor(start / P) * P};
      } else {
        dashes = listed_dashes(sp, phi, P, style.dash_on, closed);
      }
      if (dashes) {
        Stroke st = proto;
        st.dash = std::move(dashes->dash);
        st.dash_offset = dashes->offset;
        st.closed = closed;
        if (closed) p.pop_back();
        st.points = std::move(p);
        out.push_back(std::move(st));
        return;
      }
    }
    if (style.dash_period_px > 0.0) {  // each dash its own stroke; opacity by where it lies
      const auto pieces = split_dashes(p, none, phi, style.dash_period_px, style.dash_on);
      const std::vector<double> sp = arc_lengths(p);
      const double total_s = sp.back();
      for (const auto& [i0, i1] : pieces) {
        Stroke st = proto;
        const double t = total_s > 0.0 ? (sp[i0] + sp[i1]) * 0.5 / total_s : 0.0;
        st.color.a = style.color.a * (1.0 - style.alpha_fade * t) * sample_profile(style.texture_alpha, t);
        std::vector<glm::dvec2> piece(p.begin() + ptrdiff_t(i0), p.begin() + ptrdiff_t(i1) + 1);
        st.cubic = smooth;
        st.points = smooth ? catmull_rom(piece, false) : std::move(piece);
        out.push_back(std::move(st));
      }
      return;
    }
    const std::vector<size_t> starts = cut_bands(none);
    for (int b = 0; b + 1 < int(starts.size()); ++b) {
      std::vector<glm::dvec2> piece(p.begin() + starts[b], p.begin() + starts[b + 1] + 1);
      if (piece.size() < 2) continue;
      Stroke st = proto;
      st.color.a = banded ? band_alpha(b) : style.color.a;
      st.closed = closed && !banded;
      if (st.closed) piece.pop_back();
      st.cubic = smooth && piece.size() >= 2;
      st.points = st.cubic ? catmull_rom(piece, st.closed) : std::move(piece);
      out.push_back(std::move(st));
    }
    return;
  }

  // Outline: ribs, then the polygon (per band).
  proto.paint = Paint::Fill;
  proto.closed = true;
  proto.width = style.width_px;
  std::vector<double> half(width.size());
  for (size_t i = 0; i < width.size(); ++i) half[i] = width[i] * 0.5;
  std::vector<glm::dvec2> r;
  if (closed) {
    r = ribs(ring(p), std::vector<double>(half.begin(), half.end() - 1), true, style.miter_limit);
    r.push_back(r[0]);
  } else {
    r = ribs(p, half, false, style.miter_limit);
  }
  // One piece of the outline, vertices i0..i1, as filled polygons of opacity alpha.
  auto outline_piece = [&](size_t i0, size_t i1, double alpha) {
    std::vector<glm::dvec2> left, right;
    for (size_t i = i0; i <= i1; ++i) left.push_back(p[i] + r[i]), right.push_back(p[i] - r[i]);
    if (left.size() < 2) return;
    std::vector<std::vector<glm::dvec2>> polys;
    if (clean) polys = clean_outline(left, right);
    else polys.push_back(outline_polygon(left, right));
    for (auto& poly : polys) {
      if (poly.size() < 3) continue;
      Stroke st = proto;
      st.color.a = alpha;
      st.points = std::move(poly);
      out.push_back(std::move(st));
    }
  };
  if (style.dash_period_px > 0.0) {  // each dash its own polygon, opaque as the style
    for (const auto& [i0, i1] : split_dashes(p, r, phi, style.dash_period_px, style.dash_on))
      outline_piece(i0, i1, style.color.a);
    return;
  }
  const std::vector<size_t> starts = cut_bands(r);
  for (int b = 0; b + 1 < int(starts.size()); ++b)
    outline_piece(starts[size_t(b)], starts[size_t(b) + 1], banded ? band_alpha(b) : style.color.a);
}

std::vector<Stroke> stylize_paths(const std::vector<Path>& paths, const StyleFrame& frame,
                                  const StyleFrame& first, const StyleOptions& opt) {
  std::vector<Stroke> out;
  out.reserve(paths.size());
  for (const Path& path : paths) {
    const MeshCue* cue = path.mesh < frame.meshes.size() ? &frame.meshes[path.mesh] : nullptr;
    const MeshCue* first_cue = path.mesh < first.meshes.size() ? &first.meshes[path.mesh] : nullptr;
    stylize_path(path, opt.style_for(path.mesh, path.kind), cue, first_cue, opt.clean_outlines, out);
  }
  return out;
}

}  // namespace inkline
