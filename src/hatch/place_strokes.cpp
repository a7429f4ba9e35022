#include "hatch/place_strokes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/errors.h"
#include "core/random.h"
#include "core/tolerances.h"
#include "hatch/carry_strokes.h"
#include "hatch/tone_error.h"

namespace inkline {
namespace {

constexpr int kLevels = 256;  // buckets of the priority queue: floor of the difference

// The placement state: the difference image, the bucket queue over it and the render image.
class Placer {
 public:
  Placer(const ToneImage& tone, const DirectionImage& dir, const SilhouetteImage& lines,
         const HatchOptions& opt)
      : tone_(tone), dir_(dir), lines_(lines), opt_(opt), w_(tone.width), h_(tone.height) {
    const size_t n = size_t(w_) * size_t(h_);
    diff_.assign(n, 0.0f);
    key_.assign(n, -1);
    white_.assign(n, 1.0f);
    cover_.assign(n, 0.0f);
    buckets_.resize(kLevels);
    for (size_t i = 0; i < n; ++i)
      if (tone_.object[i]) diff_[i] = 255.0f - float(tone_.tone[i]);
    // Pixels in reverse order, so that popping the back of a bucket takes the top-left first.
    for (size_t k = n; k-- > 0;)
      if (tone_.object[k] && !lines_.line[k]) set_key(k, key_of(diff_[k]));
  }

  // The next centre pixel: the largest difference among pixels not yet tried or suppressed;
  // -1 when that difference is below the tolerance.
  long next() {
    while (top_ >= 0) {
      auto& b = buckets_[size_t(top_)];
      while (!b.empty()) {
        const uint32_t i = b.back();
        b.pop_back();
        if (key_[i] != top_) continue;  // stale entry
        key_[i] = -1;                   // taken: never tried twice
        if (diff_[i] < opt_.tolerance) return -1;
        return long(i);
      }
      --top_;
    }
    return -1;
  }

  double difference(size_t i) const { return diff_[i]; }
  // Whether pixel i is within the nearness a carried stroke is held to (the inner share of
  // the distance: hysteresis, so that strokes placed at the edge of a neighbour's reach the
  // frame before survive a small move towards it).
  bool crowded_for_carried(size_t i) const { return suppressed_.size() && suppressed_[i] == 2; }

  // Builds the stroke centred on pixel i (§3(3): end points, blur, overdraw check); its path is
  // empty when it has no length.
  HatchStroke build(size_t i) const {
    const int cx = int(i % size_t(w_)), cy = int(i / size_t(w_));
    return build(i, {cx + 0.5, cy + 0.5}, opt_.overdraw, nullptr);
  }

  // The same, from a centre point anywhere in pixel i, with the overdraw limit given. like
  // (may be null): the stroke this one redraws, which it may barely outgrow: each way, it walks
  // at most as far as that stroke reached plus opt.carry_growth_px (so its ends move with its
  // centre, and it is walked the same way round).
  HatchStroke build(size_t i, glm::dvec2 centre, double overdraw, const HatchStroke* like) const {
    HatchStroke s;
    const int cx = int(i % size_t(w_)), cy = int(i / size_t(w_));
    s.centre = centre;
    s.seed = hatch_seed(cx, cy);
    s.tone = tone_.tone[i];
    // Blur profile: a tent across the virtual stroke holding the stroke's real ink (its
    // integral across is 255 · pen width), as wide as the spacing at which parallel strokes
    // match the centre's darkness, so dark → narrow and dark, bright → wide and faint; the
    // density parameter sets how narrow it may get (how close strokes may pack).
    const double ink = stroke_ink(opt_);
    const double dark = std::max(255.0 - s.tone, 1.0);
    s.blur_half_width = std::clamp(ink / dark, min_half_width(opt_), opt_.max_blur_px);
    s.blur_peak = ink / s.blur_half_width;
    // End points: 1 px steps along the direction image (bilinear, so that the path moves
    // continuously with the centre) both ways, stopping before a silhouette / crease pixel or
    // the background.
    glm::dvec2 d0 = dir_.vector_at(cx, cy);
    // How far to walk towards b (along d0) and towards a [px]: the steps, or for a redrawn
    // stroke what it reached the frame before plus the growth allowed; the last step of a
    // walk may be a fraction of one.
    double reach[2] = {double(opt_.steps), double(opt_.steps)};
    if (like) {
      if (like->path.size() >= 2 && glm::dot(d0, like->b() - like->a()) < 0.0) d0 = -d0;
      reach[0] = std::min(reach[0], like->reach_b + opt_.carry_growth_px);
      reach[1] = std::min(reach[1], like->reach_a + opt_.carry_growth_px);
    }
    std::vector<glm::dvec2> side[2];
    std::vector<double> step[2];  // the length of each step [px]
    for (int sgn = 0; sgn < 2; ++sgn) {
      glm::dvec2 pos = s.centre, prev = sgn == 0 ? d0 : -d0;
      for (double walked = 0.0; walked < reach[sgn] - tol::kHatchSamePointPx;) {
        const double len = std::min(1.0, reach[sgn] - walked);
        glm::dvec2 d = dir_.vector_near(
            pos, [this](int x, int y) { return tone_.on_object(x, y); },
            [this](int x, int y) { return doubled(x, y); });
        if (glm::dot(d, prev) < 0.0) d = -d;
        const glm::dvec2 q = pos + d * len;
        const bool clear = for_each_supercover_pixel(pos, q, w_, h_, [&](int x, int y) {
          return !lines_.at(x, y) && tone_.on_object(x, y);
        });
        if (!clear) break;
        side[sgn].push_back(q);
        step[sgn].push_back(len);
        walked += len;
        pos = q;
        prev = d;
      }
    }
    if (side[0].empty() && side[1].empty()) return s;
    // Virtual stroke: the chord between the two end points; blur perpendicular to it.
    const glm::dvec2 ea = side[1].empty() ? s.centre : side[1].back();
    const glm::dvec2 eb = side[0].empty() ? s.centre : side[0].back();
    const glm::dvec2 nrm = perpendicular(eb - ea);
    // Overdraw check, from the centre outwards: the real end is the last search point whose
    // cross-section of the subtract image stays above −overdraw.
    if (!cross_section_ok(s.centre, nrm, s, overdraw)) return s;
    size_t keep[2] = {0, 0};
    for (int sgn = 0; sgn < 2; ++sgn)
      while (keep[sgn] < side[sgn].size() && cross_section_ok(side[sgn][keep[sgn]], nrm, s, overdraw)) ++keep[sgn];
    s.reach_b = std::accumulate(step[0].begin(), step[0].begin() + long(keep[0]), 0.0);
    s.reach_a = std::accumulate(step[1].begin(), step[1].begin() + long(keep[1]), 0.0);
    s.length = s.reach_a + s.reach_b;
    if (s.length == 0.0) return s;  // no length: path stays empty
    s.path.reserve(keep[0] + keep[1] + 1);
    for (size_t k = keep[1]; k-- > 0;) s.path.push_back(side[1][k]);
    s.path.push_back(s.centre);
    for (size_t k = 0; k < keep[0]; ++k) s.path.push_back(side[0][k]);
    return s;
  }

  // Subtracts the blurred stroke, ink_share of its ink (the share it is drawn with), from the
  // difference image, lowers the priority near it and draws it on the render image.
  void accept(const HatchStroke& s, double ink_share = 1.0) {
    const glm::dvec2 a = s.a(), b = s.b();
    // Render image: the quadratic Bézier through the ends and the path's middle point, drawn
    // with the pen (white fraction left per pixel). The ink it really adds, where it overlaps
    // strokes already drawn, scales the profile subtracted from the difference image, so that
    // the difference keeps tracking the drawn ink where strokes pack closer than the pen.
    const glm::dvec2 mid = s.path[s.path.size() / 2], ctrl = 2.0 * mid - 0.5 * (a + b);
    constexpr int kPieces = tol::kHatchQuadraticChords;
    std::vector<glm::dvec2> quad;
    for (int k = 0; k <= kPieces; ++k) {
      const double t = double(k) / kPieces, r = 1.0 - t;
      quad.push_back(r * r * a + 2.0 * r * t * ctrl + t * t * b);
    }
    pen_coverage(quad, opt_.pen_width_px, w_, h_, cover_, touched_);
    double nominal = 0.0, added = 0.0;
    for (size_t i : touched_) {
      nominal += cover_[i];
      added += cover_[i] * white_[i];
      white_[i] *= 1.0f - cover_[i];
      cover_[i] = 0.0f;
    }
    touched_.clear();
    const double w = s.blur_half_width, peak = ink_share * s.blur_peak * (nominal > 0.0 ? added / nominal : 1.0);
    const double len = glm::length(b - a);
    const glm::dvec2 u = len > 0 ? (b - a) / len : glm::dvec2(1, 0), n(-u.y, u.x);
    // The path as an offset v(t) from the chord, t along it, kept monotonic in t.
    std::vector<double> pt, pv;
    for (const glm::dvec2& p : s.path) {
      const double t = glm::dot(p - a, u);
      if (!pt.empty() && t <= pt.back() + tol::kHatchSamePointPx) continue;
      pt.push_back(t);
      pv.push_back(glm::dot(p - a, n));
    }
    glm::dvec2 lo = s.path[0], hi = s.path[0];
    for (const glm::dvec2& p : s.path) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const int x0 = std::max(0, int(std::floor(lo.x - w))), x1 = std::min(w_ - 1, int(std::floor(hi.x + w)));
    const int y0 = std::max(0, int(std::floor(lo.y - w))), y1 = std::min(h_ - 1, int(std::floor(hi.y + w)));
    // Lower priority near the stroke: within near_fraction of the spacing at which parallel
    // strokes of its ink match the centre's darkness (not of the profile, which is wider where
    // dark; a stroke drawn at half its ink, half that spacing).
    const double spacing = std::min(ink_share * stroke_ink(opt_) / std::max(255.0 - s.tone, 1.0), w);
    const double near = opt_.near_fraction * spacing;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t i = size_t(y) * size_t(w_) + size_t(x);
        if (!tone_.object[i]) continue;
        const glm::dvec2 c(x + 0.5, y + 0.5);
        const double t = glm::dot(c - a, u);
        if (t < pt.front() || t > pt.back()) continue;  // flat caps
        const size_t k = size_t(std::upper_bound(pt.begin(), pt.end(), t) - pt.begin());
        double v = pv.back();
        if (k > 0 && k < pt.size())
          v = pv[k - 1] + (pv[k] - pv[k - 1]) * (t - pt[k - 1]) / (pt[k] - pt[k - 1]);
        const double dist = std::abs(glm::dot(c - a, n) - v);
        if (dist >= w) continue;
        diff_[i] -= float(peak * (1.0 - dist / w));
        if (dist <= near) suppress(i, dist <= near * opt_.carry_near_share);
        else if (key_[i] >= 0) set_key(i, key_of(diff_[i]));
      }
  }

  void suppress(size_t i, bool inner) {
    if (suppressed_.empty()) suppressed_.assign(diff_.size(), 0);
    suppressed_[i] = std::max<uint8_t>(suppressed_[i], inner ? 2 : 1);
    key_[i] = -1;
  }

  HatchPlacement finish(std::vector<HatchStroke> strokes, size_t rejected, const CarryCounts& carry) {
    HatchPlacement out;
    double sum = 0.0;
    size_t count = 0;
    for (size_t i = 0; i < diff_.size(); ++i)
      if (tone_.object[i]) sum += std::abs(double(diff_[i])), ++count;
    out.tone_error = count ? sum / double(count) : 0.0;
    out.strokes = std::move(strokes);
    out.difference = std::move(diff_);
    out.render.resize(white_.size());
    for (size_t i = 0; i < white_.size(); ++i) out.render[i] = uint8_t(std::lround(255.0f * white_[i]));
    out.rejected = rejected;
    out.carry = carry;
    return out;
  }

  int width() const { return w_; }
  int height() const { return h_; }

 private:
  static glm::dvec2 perpendicular(glm::dvec2 v) {
    const double l = glm::length(v);
    return l > 0 ? glm::dvec2(-v.y, v.x) / l : glm::dvec2(0, 1);
  }

  // Whether the subtract image (difference − blurred stroke) stays above −overdraw on the line
  // through p perpendicular to the virtual stroke, over the blur profile's width.
  bool cross_section_ok(glm::dvec2 p, glm::dvec2 nrm, const HatchStroke& s, double overdraw) const {
    const double w = s.blur_half_width, peak = s.blur_peak;
    const int reach = int(std::floor(w));
    for (int o = -reach; o <= reach; ++o) {
      const glm::dvec2 q = p + double(o) * nrm;
      if (!tone_.on_object(int(std::floor(q.x)), int(std::floor(q.y)))) continue;
      const double sub = sample(q) - peak * (1.0 - std::abs(o) / w);
      if (sub < -overdraw) return false;
    }
    return true;
  }

  // The difference image at q, bilinear between pixel centres (object pixels only).
  double sample(glm::dvec2 q) const {
    const double fx = q.x - 0.5, fy = q.y - 0.5;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const double ax = fx - x0, ay = fy - y0;
    double sum = 0.0, wsum = 0.0;
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int x = x0 + dx, y = y0 + dy;
        if (!tone_.on_object(x, y)) continue;
        const double wt = (dx ? ax : 1.0 - ax) * (dy ? ay : 1.0 - ay);
        sum += wt * diff_[size_t(y) * size_t(w_) + size_t(x)];
        wsum += wt;
      }
    return wsum > 0.0 ? sum / wsum : 0.0;
  }

  // dir_.doubled_at(x, y), computed once per pixel: the walks sample each pixel many times.
  glm::dvec2 doubled(int x, int y) const {
    const size_t i = size_t(y) * size_t(w_) + size_t(x);
    if (doubled_.empty()) doubled_.resize(diff_.size(), glm::dvec2(kUnset));
    if (doubled_[i].x == kUnset) doubled_[i] = dir_.doubled_at(x, y);
    return doubled_[i];
  }
  static constexpr double kUnset = 2.0;  // no cosine

  static int key_of(float d) { return d < 0.0f ? -1 : std::min(kLevels - 1, int(d)); }

  void set_key(size_t i, int k) {
    if (key_[i] == k) return;
    key_[i] = k;
    if (k < 0) return;
    buckets_[size_t(k)].push_back(uint32_t(i));
    top_ = std::max(top_, k);
  }

  const ToneImage& tone_;
  const DirectionImage& dir_;
  const SilhouetteImage& lines_;
  const HatchOptions& opt_;
  int w_, h_;
  std::vector<float> diff_;
  std::vector<int16_t> key_;       // current bucket of each pixel, −1 = not in the queue
  std::vector<float> white_;       // render image: fraction of white left [0, 1]
  std::vector<float> cover_;       // scratch of pen_coverage, zero between strokes
  std::vector<size_t> touched_;
  std::vector<uint8_t> suppressed_;
  mutable std::vector<glm::dvec2> doubled_;  // cache of doubled(), kUnset where not yet read
  std::vector<std::vector<uint32_t>> buckets_;
  int top_ = -1;
};

}  // namespace

double stroke_ink(const HatchOptions& opt) {
  return 255.0 * opt.pen_width_px / std::clamp(opt.density, tol::kHatchMinDensity, 1.0);
}

double min_half_width(const HatchOptions& opt) { return std::max(opt.blur_black_px, opt.pen_width_px); }

uint64_t hatch_seed(int x, int y) {
  return mix64((uint64_t(uint32_t(x)) << 32) | uint64_t(uint32_t(y)));
}

HatchPlacement place_strokes(const ToneImage& tone, const DirectionImage& direction,
                             const SilhouetteImage& lines, const HatchOptions& opt,
                             const std::vector<HatchStroke>* previous, bool first_frame) {
  if (direction.width != tone.width || direction.height != tone.height ||
      lines.width != tone.width || lines.height != tone.height)
    throw InternalError("inkline: hatching images differ in size");
  Placer placer(tone, direction, lines, opt);
  std::vector<HatchStroke> strokes;
  size_t rejected = 0;
  CarryCounts carry;
  // A stroke of a sequence is drawn with its tone value (§4, `fade`) of its ink, unless fading
  // is off; placement credits it with that share.
  auto drawn_share = [&](const HatchStroke& s) { return opt.fade == HatchFade::Off ? 1.0 : s.fade; };

  // Strokes of the previous frame first, at their (moved) centres (§4 ii–v).
  if (previous) {
    for (const HatchStroke& old : *previous) {
      if (strokes.size() >= opt.max_strokes) break;
      const int x = int(std::floor(old.centre.x)), y = int(std::floor(old.centre.y));
      if (!tone.on_object(x, y) || lines.at(x, y)) {
        ++carry.off_surface;
        continue;
      }
      const size_t i = size_t(y) * size_t(tone.width) + size_t(x);
      if (placer.crowded_for_carried(i)) {
        ++carry.crowded;
        continue;
      }
      if (placer.difference(i) < opt.tolerance * opt.carry_tone_share) {  // dark enough already
        ++carry.tone;
        continue;
      }
      HatchStroke s = placer.build(i, old.centre, opt.overdraw * opt.carry_overdraw_share, &old);
      if (s.path.empty() || s.length < opt.min_length_px) {
        ++carry.overdraw;
        continue;
      }
      if (std::abs(s.length - old.length) > opt.max_length_change * old.length) {
        ++carry.length;
        continue;
      }
      s.seed = old.seed;
      s.face = old.face;
      s.bary = old.bary;
      s.age = old.age;
      s.frames_left = old.frames_left;
      s.fade = stroke_fade(s.age, s.frames_left, opt.fade_frames);
      s.moved_px = old.moved_px;
      placer.accept(s, drawn_share(s));
      strokes.push_back(std::move(s));
      ++carry.kept;
    }
  }

  // New strokes, largest difference first, until it falls below the tolerance (§3(3)).
  while (strokes.size() < opt.max_strokes) {
    const long i = placer.next();
    if (i < 0) break;
    HatchStroke s = placer.build(size_t(i));
    if (s.path.empty() || s.length < opt.min_length_px) {
      ++rejected;  // too short: images unchanged
      continue;
    }
    if (previous) {  // born now (§4), or drawn in full in a sequence's first frame
      s.frames_left = stroke_lifetime(s.seed, opt);
      s.age = first_frame ? opt.fade_frames : 0;
      s.fade = stroke_fade(s.age, s.frames_left, opt.fade_frames);
    }
    placer.accept(s, previous ? drawn_share(s) : 1.0);
    strokes.push_back(std::move(s));
  }
  return placer.finish(std::move(strokes), rejected, carry);
}

}  // namespace inkline
