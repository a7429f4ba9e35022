#include "particles/path_phase.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/math.h"
#include "particles/phase.h"
#include "particles/segment_grid.h"

namespace inkline {
namespace {

/// A particle lies on a path when its middle is within this of it (particles and paths are
/// both on the edges' projections: they differ by the corrections' moves).
constexpr double kReachPx = 1.0;  // [output px]
/// §6.5 runs on bins of knots this share of the period long.
constexpr double kBinShare = 0.25;  // [1]
/// Cells of the grid the particles are found by.
constexpr double kCellPx = 2.0;  // [output px]

struct Knot {
  double s;      // arc length of the particle's beginning, projected on the path [output px]
  uint32_t particle;
  int sign;      // +1: the particle runs along the path; −1: against it
};

/// Two phases within this of each other agree (a path's consensus).
constexpr double kAgreePx = 1.0;  // [output px]
/// A knot whose every phase is farther than this share of the period from what the path's
/// consensus (or, stretching, its last knot) predicts has no phase for this path.
constexpr double kOutlierShare = 0.25;  // [1]

// The phases each knot's particle brought (the former paths nearby), read along the path
// (negated for a particle running against it), not yet brought into [0, P).
std::vector<std::vector<double>> knot_options(const std::vector<Knot>& knots, const std::vector<Particle>& particles) {
  std::vector<std::vector<double>> out(knots.size());
  for (size_t k = 0; k < knots.size(); ++k) {
    const Particle& p = particles[knots[k].particle];
    if (!p.has_phase) continue;
    const std::vector<double> mine = p.carried.empty() ? std::vector<double>{p.phase} : p.carried;
    for (double c : mine) out[k].push_back(knots[k].sign * c);
  }
  return out;
}

// Each knot's phase along the path: of the phases its particle brought (the former paths
// nearby), the one that agrees with the path. The path's consensus is the phase at its
// beginning most knots agree on (within kAgreePx); non-stretching, each knot takes the phase
// nearest the consensus; stretching, the one nearest what the knot before predicts.
std::vector<std::optional<double>> agreeing_phases(const std::vector<Knot>& knots,
                                                   const std::vector<Particle>& particles, double P,
                                                   bool stretching) {
  std::vector<std::vector<double>> options = knot_options(knots, particles);
  std::vector<std::pair<double, uint32_t>> at0;  // each option, evaluated at the path's beginning
  for (size_t k = 0; k < knots.size(); ++k)
    for (double& c : options[k]) {
      c = phase::norm(c, P);
      at0.emplace_back(phase::norm(c - knots[k].s, P), uint32_t(k));
    }
  std::vector<std::optional<double>> h(knots.size());
  if (at0.empty()) return h;
  // The densest window of width 2 kAgreePx on the circle of the period.
  std::sort(at0.begin(), at0.end());
  size_t best_i = 0, best_n = 0;
  // Two pointers over the options unwrapped round the circle: the window [i, j] (j may pass
  // the end, wrapping) holds the options within 2 kAgreePx after option i.
  const size_t m = at0.size();
  for (size_t i = 0, j = 0; i < m; ++i) {
    j = std::max(j, i);
    while (j + 1 - i < m && phase::norm(at0[(j + 1) % m].first - at0[i].first, P) <= 2.0 * kAgreePx) ++j;
    if (j + 1 - i > best_n) best_n = j + 1 - i, best_i = i;
  }
  std::vector<phase::Weighted> window;
  for (size_t k = 0; k < best_n; ++k) window.push_back({at0[(best_i + k) % m].first, 1.0});
  const double consensus = phase::avg(window, P);

  const double outlier = kOutlierShare * P;
  std::optional<double> last;
  double last_s = 0.0;
  for (size_t k = 0; k < knots.size(); ++k) {
    if (options[k].empty()) continue;
    const double want = stretching && last ? phase::norm(*last + (knots[k].s - last_s), P)
                                           : phase::norm(consensus + knots[k].s, P);
    double pick = options[k][0], off = std::abs(phase::diff(want, pick, P));
    for (double c : options[k])
      if (const double o = std::abs(phase::diff(want, c, P)); o < off) pick = c, off = o;
    if (off > outlier) continue;
    h[k] = pick;
    last = pick, last_s = knots[k].s;
  }
  return h;
}

/// Two runs of knots whose patterns differ by more than this share of the period are drawn
/// apart (a dash displaced by less does not read as a jump: the crawl measure's P/8).
constexpr double kRunAgreeShare = 0.125;  // [1]
/// A new run starts only where at least this many knots after the first agree with it.
constexpr size_t kRunSupport = 2;
/// A piece of a path between two cuts is at least this long.
constexpr double kMinPiecePx = 2.0;  // [output px]

/// A stretch of consecutive knots whose phases agree on one pattern: first .. last (knots
/// with no phase, or an outlier's, inside it included).
struct Run {
  size_t first = 0, last = 0;
};

// Non-stretching: the knots cut into runs that each agree on one pattern (within
// kRunAgreeShare · P), where the former paths they came from disagree: the dashes then stay
// where each was drawn, and the pattern breaks once, between the runs, instead of jumping
// along the whole minority run. h: each knot's phase in its run (none: an outlier, or no
// phase). One run, or none, when they all agree.
std::vector<Run> phase_runs(const std::vector<Knot>& knots, const std::vector<Particle>& particles, double P,
                            std::vector<std::optional<double>>& h) {
  const double agree = kRunAgreeShare * P;
  std::vector<std::vector<double>> at0 = knot_options(knots, particles);  // as the phase at s = 0
  for (size_t k = 0; k < knots.size(); ++k)
    for (double& c : at0[k]) c = phase::norm(c - knots[k].s, P);
  auto near = [&](size_t k, double want) -> std::optional<double> {  // k's option nearest want
    std::optional<double> best;
    double off = agree;
    for (double c : at0[k])
      if (const double o = std::abs(phase::diff(want, c, P)); o <= off) best = c, off = o;
    return best;
  };
  h.assign(knots.size(), std::nullopt);
  std::vector<Run> runs;
  double sx = 0.0, sy = 0.0;  // the current run's options as unit vectors on the period's circle
  auto mean = [&] { return phase::norm(std::atan2(sy, sx) * P / (2.0 * kPi), P); };
  auto add = [&](size_t k, double c) {
    h[k] = phase::norm(c + knots[k].s, P);
    sx += std::cos(2.0 * kPi * c / P), sy += std::sin(2.0 * kPi * c / P);
    runs.back().last = k;
  };
  for (size_t k = 0; k < knots.size(); ++k) {
    if (at0[k].empty()) continue;
    if (!runs.empty())
      if (const auto c = near(k, mean())) {
        add(k, *c);
        continue;
      }
    // A run starts here when kRunSupport of the next 2 kRunSupport knots with a phase agree
    // with one of this knot's (the first run: whichever the most agree with).
    std::optional<double> start;
    size_t best = 0;
    for (double c : at0[k]) {
      size_t support = 0;
      for (size_t j = k + 1, seen = 0; j < knots.size() && seen < 2 * kRunSupport; ++j) {
        if (at0[j].empty()) continue;
        ++seen;
        support += near(j, c).has_value();
      }
      if (!start || support > best) start = c, best = support;
    }
    if (!runs.empty() && best < kRunSupport) continue;  // an outlier: no phase
    runs.push_back({k, k});
    sx = sy = 0.0;
    add(k, *start);
  }
  return runs;
}

}  // namespace

PathPhaseStats path_phase(std::vector<Path>& paths, std::vector<Particle>& particles,
                          const PeriodOf& period_of, const StrokePhaseOptions& sp,
                          const ParticleOptions& opt, const std::vector<uint8_t>* only) {
  PathPhaseStats out;
  std::vector<uint32_t> seen(particles.size(), 0);  // stamp: 1 + the path that met it last
  std::vector<uint8_t> claimed(particles.size(), 0);
  const double cos_similar = std::cos(radians(opt.similar_direction_deg));

  // The particles by the grid cells their span passes.
  std::vector<glm::dvec2> from(particles.size()), to(particles.size());
  for (size_t i = 0; i < particles.size(); ++i) from[i] = particles[i].a, to[i] = particles[i].b;
  const SegmentGrid grid(from, to, kCellPx);

  std::vector<Path> split;  // the paths, those cut between runs in their pieces
  split.reserve(paths.size());
  for (size_t pi = 0; pi < paths.size(); ++pi) {
    Path& path = paths[pi];
    const double P = period_of(path.mesh, path.kind);
    if (!(P > 0.0) || path.points.size() < 2 || (only && !(*only)[pi])) {
      split.push_back(std::move(path));
      continue;
    }
    std::vector<glm::dvec2> q = path.points;
    if (path.closed) q.push_back(q[0]);
    const std::vector<double> S = arc_lengths(q);

    // The particles along it: within kReachPx of a piece, in a similar direction either way.
    std::vector<Knot> knots;
    for (size_t i = 1; i < q.size(); ++i) {
      const double len = S[i] - S[i - 1];
      if (!(len > 0.0)) continue;
      const glm::dvec2 t = (q[i] - q[i - 1]) / len;
      const int steps = 1 + int(std::ceil(len / grid.cell()));
      for (int k = 0; k <= steps; ++k)
        grid.near(q[i - 1] + t * (len * k / steps), [&](uint32_t l) {
          if (seen[l] == pi + 1) return;
          const Particle& p = particles[l];
          if (p.mesh != path.mesh || p.period != P) return;
          const double along = glm::dot(p.dir, t);
          if (std::abs(along) < cos_similar) return;
          // The particle's middle within reach of this piece.
          const glm::dvec2 m = (p.a + p.b) * 0.5;
          const double u = std::clamp(glm::dot(m - q[i - 1], t), 0.0, len);
          if (glm::length(m - (q[i - 1] + t * u)) > kReachPx) return;
          seen[l] = uint32_t(pi + 1);
          knots.push_back({S[i - 1] + glm::dot(p.a - q[i - 1], t), l, along > 0.0 ? 1 : -1});
        });
    }
    std::stable_sort(knots.begin(), knots.end(), [](const Knot& a, const Knot& b) { return a.s < b.s; });

    // Non-stretching, an open path over runs of knots that disagree is cut between them.
    std::vector<std::optional<double>> h;
    std::vector<double> cuts;  // arc lengths, increasing, inside the path
    if (!sp.stretching && !path.closed) {
      const std::vector<Run> runs = phase_runs(knots, particles, P, h);
      for (size_t r = 0; r + 1 < runs.size(); ++r) {
        const double c = 0.5 * (knots[runs[r].last].s + knots[runs[r + 1].first].s);
        if (c - (cuts.empty() ? 0.0 : cuts.back()) < kMinPiecePx || S.back() - c < kMinPiecePx) continue;
        cuts.push_back(c);
      }
      if (cuts.size() + 1 < runs.size()) cuts.clear();  // a piece would be too short: one pattern, as before
    }
    if (cuts.empty()) h = agreeing_phases(knots, particles, P, sp.stretching);

    // Each piece's phase: its knots' phases gathered in bins (§6.5 then sees knots far enough
    // apart for pdist to tell the pattern's stretch from their noise), §6.5 on the bins, then
    // the phase at each vertex: linear between bins.
    struct Piece {
      std::vector<double> d, kp;
    };
    std::vector<Piece> pieces(cuts.size() + 1);
    auto piece_of = [&](double s) { return size_t(std::upper_bound(cuts.begin(), cuts.end(), s) - cuts.begin()); };
    const double bin = P * kBinShare;
    for (size_t k0 = 0; k0 < knots.size();) {
      const size_t piece = piece_of(knots[k0].s);
      const double end = piece < cuts.size() ? cuts[piece] : std::numeric_limits<double>::infinity();
      std::vector<double> d;
      std::vector<std::optional<double>> hb;
      size_t k = k0;
      for (; k < knots.size() && knots[k].s < end;) {
        size_t e = k;
        double s_sum = 0.0;
        size_t defined = 0;
        for (; e < knots.size() && knots[e].s < knots[k].s + bin && knots[e].s < end; ++e)
          if (h[e]) s_sum += knots[e].s, ++defined;
        if (defined == 0) {
          d.push_back(knots[k].s);
          hb.emplace_back();
        } else {
          const double s_mid = s_sum / double(defined);
          std::vector<phase::Weighted> at;
          for (size_t i = k; i < e; ++i)
            if (h[i]) at.push_back({phase::norm(*h[i] + (s_mid - knots[i].s), P), 1.0});
          d.push_back(s_mid);
          hb.emplace_back(phase::avg(at, P));
        }
        k = e;
      }
      std::vector<double> kp = knot_phases(d, hb, P, sp);
      // The carried phase settles toward the pattern started at the path's beginning (phase =
      // arc length, what a path without a frame before takes), a share of the way a frame.
      for (size_t j = 0; j < kp.size(); ++j) kp[j] += opt.settle * phase::diff(kp[j], d[j], P);
      pieces[piece] = {std::move(d), std::move(kp)};
      k0 = k;
    }
    auto phase_in = [&](size_t piece, double s) {  // the unwrapped phase at arc length s
      const std::vector<double>& d = pieces[piece].d;
      const std::vector<double>& kp = pieces[piece].kp;
      if (kp.empty()) return s;
      if (s <= d.front()) return kp.front() - (d.front() - s);
      if (s >= d.back()) return kp.back() + (s - d.back());
      const size_t j = size_t(std::upper_bound(d.begin(), d.end(), s) - d.begin()) - 1;
      const double span = d[j + 1] - d[j];
      return kp[j] + (kp[j + 1] - kp[j]) * (span > 0.0 ? (s - d[j]) / span : 0.0);
    };
    auto phase_at = [&](double s) { return phase_in(piece_of(s), s); };
    // The particles take their phase back, where the path draws it.
    for (const Knot& k : knots) {
      if (claimed[k.particle]) continue;
      claimed[k.particle] = 1;
      ++out.claimed;
      particles[k.particle].has_phase = true;
      particles[k.particle].phase = phase::norm(k.sign * phase_at(k.s), P);
    }
    if (cuts.empty()) {
      path.phase.resize(q.size());
      for (size_t v = 0; v < q.size(); ++v) path.phase[v] = phase_at(S[v]);
      split.push_back(std::move(path));
      continue;
    }
    // The pieces, each with its own pattern: the same line, drawn in parts.
    ++out.cut_paths;
    for (size_t c = 0; c <= cuts.size(); ++c) {
      const double from = c == 0 ? 0.0 : cuts[c - 1], to = c < cuts.size() ? cuts[c] : S.back();
      Path piece;
      piece.kind = path.kind;
      piece.mesh = path.mesh;
      auto add = [&](double s) {  // the path's point at arc length s
        const size_t i = std::clamp<size_t>(size_t(std::upper_bound(S.begin(), S.end(), s) - S.begin()), 1, q.size() - 1);
        const double len = S[i] - S[i - 1];
        const double f = len > 0.0 ? std::clamp((s - S[i - 1]) / len, 0.0, 1.0) : 0.0;
        piece.points.push_back(q[i - 1] + (q[i] - q[i - 1]) * f);
        if (path.depth.size() == q.size()) piece.depth.push_back(path.depth[i - 1] + (path.depth[i] - path.depth[i - 1]) * f);
        piece.phase.push_back(phase_in(c, s));
      };
      add(from);
      for (size_t v = 0; v < q.size(); ++v)
        if (S[v] > from && S[v] < to) {
          piece.points.push_back(q[v]);
          if (path.depth.size() == q.size()) piece.depth.push_back(path.depth[v]);
          piece.phase.push_back(phase_in(c, S[v]));
        }
      add(to);
      split.push_back(std::move(piece));
    }
    out.pieces += cuts.size() + 1;
  }
  paths = std::move(split);
  return out;
}

}  // namespace inkline
