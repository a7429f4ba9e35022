#include "particles/centre_phase.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/limits.h"
#include "core/math.h"
#include "particles/segment_grid.h"

namespace inkline {
namespace {

/// A centre is held on a line within this share of the period of it: P/8, the distance at
/// which a dash that moved reads as another (the crawl measure's, docs/accuracy.md).
constexpr double kReachShare = 0.125;  // [1]
/// Two centres kept on one path are at least this share of the period apart: the gap
/// between two dashes is then at least half the pattern's (the dashed preset's 8 px: 4 px).
constexpr double kMinSpacingShare = 0.75;  // [1]
/// A gap between kept centres this share of the period long or longer gets new centres.
constexpr double kInsertSpacingShare = 1.5;  // [1]
/// Gaps between the on-parts are at least this long, whatever the pattern's on share.
constexpr double kMinGapPx = 0.25;  // [output px]
/// A path no centre reached continues the pattern of a centre this share of the period from
/// one of its ends, beyond it.
constexpr double kJoinShare = 0.5;  // [1]
/// A centre held at an open path's end is put this far inside it, so that a reader of the
/// file (coordinates written to 1/256 px) finds it on the path.
constexpr double kEndMarginPx = 0.05;  // [output px]
/// Two centres closer than this share of the period are one dash (the crawl measure's P/8):
/// where two patterns meet, the nearer is kept; farther apart, the path is cut between them.
constexpr double kSameDashShare = 0.125;  // [1]
/// Pieces a path is cut into where two former patterns meet are at least this long.
constexpr double kMinPiecePx = 2.0;  // [output px]
/// Patterns of a shorter period are left to the particles (a centre per half pixel or less).
constexpr double kMinPeriodPx = limits::kMinDashPeriodPx;  // [output px]
/// Two arc lengths closer than this are one vertex.
constexpr double kSameArcPx = 1e-9;  // [output px]

// One segment of this frame's periodic paths, for the grid.
struct Piece {
  uint32_t path;
  double s0;  // arc length at a along the path [output px]
  glm::dvec2 a, b;
  bool first, last;  // an open path's first or last piece: the line reaches on beyond its end
};

// A centre of this frame (on its path) or of the frame before (path: kNoPath; or, where the
// claims are made, the index of the path of the frame before that drew it).
constexpr uint32_t kNoPath = UINT32_MAX;
struct Mark {
  glm::dvec2 p;
  uint32_t mesh;
  double period;
  uint32_t path;  // of this frame, or of the frame before (old centres)
  glm::dvec2 dir{0.0};
};

// A centre of the frame before, moved onto a path of this one.
struct Claim {
  double dist;  // from the centre to the path [output px]
  double s;     // arc length of the nearest point along the path [output px]
  uint32_t path;
  bool beyond = false;  // s lies beyond the path's end, on the line its end segment reaches on
  uint32_t source = 0;  // the path of the frame before that drew the centre
};

// A path within reach of a centre.
struct Reach {
  Claim at;         // the path's nearest point to the centre
  bool beyond;      // that is the path's end, with the centre beyond it
  double s_beyond;  // the centre's projection on the line the end segment reaches on
};

// Where arc length x lies along a line of arc lengths s, clamped to its ends: on the segment
// from vertex j − 1 to j, at t along it.
struct ArcPlace {
  size_t j;
  double t;
};
ArcPlace arc_place(const std::vector<double>& s, double x) {
  const size_t j = std::clamp<size_t>(size_t(std::upper_bound(s.begin(), s.end(), x) - s.begin()), 1, s.size() - 1);
  const double len = s[j] - s[j - 1];
  return {j, len > 0.0 ? std::clamp((x - s[j - 1]) / len, 0.0, 1.0) : 0.0};
}

// The point at arc length x along q (s: its arc lengths), clamped to its ends.
glm::dvec2 point_on(const std::vector<glm::dvec2>& q, const std::vector<double>& s, double x) {
  const ArcPlace a = arc_place(s, x);
  return q[a.j - 1] + (q[a.j] - q[a.j - 1]) * a.t;
}

// The unit direction out of a line at its first (or last) point, along its first (last)
// segment of non-zero length.
glm::dvec2 outward(const std::vector<glm::dvec2>& q, bool at_last) {
  for (size_t j = 1; j < q.size(); ++j) {
    const glm::dvec2 d = at_last ? q[q.size() - 1] - q[q.size() - 1 - j] : q[0] - q[j];
    const double len = glm::length(d);
    if (len > 0.0) return d / len;
  }
  return glm::dvec2(0.0);
}

// A path as drawn, with its arc lengths.
struct Line {
  std::vector<glm::dvec2> q;  // path_polyline(path)
  std::vector<double> s;      // arc_lengths(q)
  double length() const { return s.empty() ? 0.0 : s.back(); }
};

// The arc lengths of the centres of one path: the carried ones (sorted, spaced at least
// min_spacing apart) with new ones put in the wide gaps. L: the path's length.
std::vector<double> filled(std::vector<double> kept, double L, bool closed, double P, size_t& inserted) {
  std::vector<double> out;
  const size_t m = kept.size();
  for (size_t i = 0; i < m; ++i) {
    out.push_back(kept[i]);
    if (i + 1 == m && !closed) break;
    const double next = i + 1 < m ? kept[i + 1] : kept[0] + L;
    const double d = next - kept[i];
    if (d < kInsertSpacingShare * P) continue;
    const int pieces = std::max(2, int(std::lround(d / P)));
    for (int k = 1; k < pieces; ++k) {
      double s = kept[i] + d * k / pieces;
      if (s >= L) s -= L;
      out.push_back(s);
      ++inserted;
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Sets the path's phase from its centres c (sorted arc lengths in [0, L]), the first at
// phase base: slope 1 within h of each centre and beyond the ends, even in between. Inserts
// vertices where the slope changes.
void set_phase(Path& path, const Line& line, const std::vector<double>& c, double base, double P, double h) {
  const std::vector<glm::dvec2>& q = line.q;
  const std::vector<double>& s = line.s;
  const double L = s.back();
  const size_t m = c.size();
  // Knots (arc length, phase), increasing; a closed path's wrap by one centre either side.
  std::vector<std::pair<double, double>> knots;
  auto add_centre = [&](double at, double phase) {
    knots.emplace_back(at - h, phase - h);
    knots.emplace_back(at + h, phase + h);
  };
  if (path.closed) add_centre(c[m - 1] - L, base + double(m - 1) * P - double(m) * P);
  for (size_t i = 0; i < m; ++i) add_centre(c[i], base + double(i) * P);
  if (path.closed) add_centre(c[0] + L, base + double(m) * P);
  auto phase_at = [&](double x) {
    if (x <= knots.front().first) return knots.front().second - (knots.front().first - x);
    if (x >= knots.back().first) return knots.back().second + (x - knots.back().first);
    const auto it = std::upper_bound(knots.begin(), knots.end(), x,
                                     [](double v, const std::pair<double, double>& k) { return v < k.first; });
    const auto& [x1, y1] = *it;
    const auto& [x0, y0] = *(it - 1);
    return x1 - x0 > 0.0 ? y0 + (y1 - y0) * (x - x0) / (x1 - x0) : y0;
  };
  // The vertices: the path's own and the knots inside it, in order of arc length.
  std::vector<glm::dvec2> np;
  std::vector<double> nd, nphi;
  const bool has_depth = path.depth.size() == path.points.size();
  auto depth_at = [&](size_t i) { return has_depth ? path.depth[i % path.points.size()] : 0.0; };
  size_t k = 0;
  for (size_t i = 0; i + 1 < q.size(); ++i) {
    np.push_back(q[i]), nd.push_back(depth_at(i)), nphi.push_back(phase_at(s[i]));
    const double len = s[i + 1] - s[i];
    while (k < knots.size() && knots[k].first <= s[i] + kSameArcPx) ++k;
    for (; k < knots.size() && knots[k].first < s[i + 1] - kSameArcPx; ++k) {
      const double t = len > 0.0 ? (knots[k].first - s[i]) / len : 0.0;
      np.push_back(q[i] + (q[i + 1] - q[i]) * t);
      nd.push_back(depth_at(i) + (depth_at(i + 1) - depth_at(i)) * t);
      nphi.push_back(knots[k].second);
    }
  }
  if (path.closed) {
    nphi.push_back(phase_at(L));  // the return to the first point
  } else {
    np.push_back(q.back()), nd.push_back(depth_at(q.size() - 1)), nphi.push_back(phase_at(L));
  }
  path.points = std::move(np);
  if (has_depth) path.depth = std::move(nd);
  path.phase = std::move(nphi);
}

}  // namespace

std::vector<PatternCentre> pattern_centres(const Path& path, double P) {
  std::vector<PatternCentre> out;
  if (!(P > 0.0) || path.phase.empty()) return out;
  const std::vector<glm::dvec2> q = path_polyline(path);
  if (q.size() < 2 || path.phase.size() != q.size()) return out;
  for (size_t j = 0; j + 1 < q.size(); ++j) {
    const double a = path.phase[j], b = path.phase[j + 1];
    const glm::dvec2 d = q[j + 1] - q[j];
    const double len = glm::length(d);
    if (!(b > a) || !(len > 0.0)) continue;
    const bool last = j + 2 == q.size() && !path.closed;  // an open path's end is on it
    for (double k = std::ceil(a / P); k * P < b || (last && k * P <= b); k += 1.0)
      out.push_back({q[j] + d * ((k * P - a) / (b - a)), d / len});
  }
  return out;
}

namespace {

// Each periodic path (period > 0, 2 points or more) as drawn; the others' lines are empty.
std::vector<Line> periodic_lines(const std::vector<Path>& paths, const PeriodOf& period_of) {
  std::vector<Line> out(paths.size());
  for (size_t i = 0; i < paths.size(); ++i)
    if (paths[i].points.size() >= 2 && period_of(paths[i].mesh, paths[i].kind) > 0.0) {
      out[i].q = path_polyline(paths[i]);
      out[i].s = arc_lengths(out[i].q);
    }
  return out;
}

// The periodic paths segment by segment (those of non-zero length), for the grid.
std::vector<Piece> line_pieces(const std::vector<Path>& paths, const std::vector<Line>& lines) {
  std::vector<Piece> out;
  for (uint32_t i = 0; i < lines.size(); ++i) {
    const std::vector<glm::dvec2>& q = lines[i].q;
    const std::vector<double>& s = lines[i].s;
    const bool open = !paths[i].closed;
    for (size_t j = 0; j + 1 < q.size(); ++j)
      if (s[j + 1] > s[j]) out.push_back({i, s[j], q[j], q[j + 1], open && j == 0, open && j + 2 == q.size()});
  }
  return out;
}

// Every centre of the frame before, onto the paths of its mesh and period within reach,
// each path at its nearest point: the claims on each path.
std::vector<std::vector<Claim>> claim_centres(const std::vector<Path>& paths, const std::vector<Piece>& pieces,
                                              const std::vector<Mark>& old, const PeriodOf& period_of,
                                              const ParticleOptions& opt) {
  std::vector<glm::dvec2> a(pieces.size()), b(pieces.size());
  for (size_t i = 0; i < pieces.size(); ++i) a[i] = pieces[i].a, b[i] = pieces[i].b;
  double longest_period = 0.0;
  for (const Mark& c : old) longest_period = std::max(longest_period, c.period);
  const SegmentGrid grid(a, b, kReachShare * longest_period);  // a cell: the farthest reach
  const double min_cos = std::cos(radians(opt.similar_direction_deg));
  std::vector<std::vector<Claim>> claims(paths.size());
  std::vector<Reach> near;
  for (const Mark& c : old) {
    const double P = c.period;
    const double reach = kReachShare * P;
    near.clear();
    grid.near(c.p, [&](uint32_t k) {
      const Piece& piece = pieces[k];
      const Path& path = paths[piece.path];
      if (path.mesh != c.mesh || period_of(path.mesh, path.kind) != P) return;
      const glm::dvec2 d = piece.b - piece.a;
      const double len = glm::length(d);
      if (std::abs(glm::dot(d / len, c.dir)) < min_cos) return;
      const double t_line = glm::dot(c.p - piece.a, d) / (len * len);
      const double t = std::clamp(t_line, 0.0, 1.0);
      const double dist = glm::length(piece.a + d * t - c.p);
      if (dist > reach) return;
      const bool beyond = (piece.first && t_line < 0.0) || (piece.last && t_line > 1.0);
      near.push_back({{dist, piece.s0 + t * len, piece.path, false, c.path}, beyond, piece.s0 + t_line * len});
    });
    // Each path's nearest point; a path it lies along (not beyond an end) before others.
    std::sort(near.begin(), near.end(), [](const Reach& x, const Reach& y) {
      if (x.at.path != y.at.path) return x.at.path < y.at.path;
      if (x.beyond != y.beyond) return !x.beyond;
      return x.at.dist != y.at.dist ? x.at.dist < y.at.dist : x.at.s < y.at.s;
    });
    near.erase(std::unique(near.begin(), near.end(),
                           [](const Reach& x, const Reach& y) { return x.at.path == y.at.path; }),
               near.end());
    // Drawn where a path runs along it; else at the end of the nearest path, which it then
    // stays on as the end comes and goes. The paths it lies beyond take its pattern on
    // past their ends (their dash there is its tail, not a dash of their own).
    const bool along = std::any_of(near.begin(), near.end(), [](const Reach& r) { return !r.beyond; });
    const Reach* nearest = nullptr;
    if (!along)
      for (const Reach& r : near)
        if (!nearest || r.at.dist < nearest->at.dist) nearest = &r;
    for (const Reach& r : near) {
      Claim cl = r.at;
      if (r.beyond && &r != nearest) cl.s = r.s_beyond, cl.beyond = true;
      claims[cl.path].push_back(cl);
    }
  }
  return claims;
}

// Where two centres drawn by different paths of the frame before come closer along an open
// path than min_spacing(path), but not as close as kSameDashShare × P (one dash then), and
// one pattern gives way to the other there (the claims on either side are not of the other's
// source: two patterns interleaved along a line are not cut apart, their crowded centres
// drop), the path is cut halfway between them (into pieces of at least kMinPiecePx), so
// that both are kept: the line in parts, each with the pattern the frame before drew on it,
// where the two patterns meet one short gap or one longer dash (two that overlap), as the
// frame before drew it (as path_phase cuts a path between particles that disagree). The pieces replace the
// path in place and in order, with its claims and lines. Returns how many paths were cut.
template <class Spacing>
size_t cut_where_patterns_meet(std::vector<Path>& paths, std::vector<Line>& lines,
                               std::vector<std::vector<Claim>>& claims, const PeriodOf& period_of,
                               Spacing min_spacing) {
  std::vector<Path> out_paths;
  std::vector<Line> out_lines;
  std::vector<std::vector<Claim>> out_claims;
  size_t cut_paths = 0;
  for (uint32_t i = 0; i < paths.size(); ++i) {
    Path& path = paths[i];
    std::vector<Claim>& cl = claims[i];
    std::vector<double> cuts;
    if (!path.closed && cl.size() >= 2) {
      const std::vector<glm::dvec2>& q = lines[i].q;
      const std::vector<double>& S = lines[i].s;
      const double L = S.back(), spacing = min_spacing(path);
      const double same_dash = kSameDashShare * period_of(path.mesh, path.kind);
      std::sort(cl.begin(), cl.end(), [](const Claim& x, const Claim& y) { return x.s < y.s; });
      for (size_t k = 1; k < cl.size(); ++k) {
        const Claim &x = cl[k - 1], &y = cl[k];
        const double apart = y.s - x.s;
        if (x.beyond || y.beyond || x.source == y.source || apart >= spacing || apart < same_dash) continue;
        // Only where one pattern gives way to the other: two interleaved are not cut apart.
        if ((k >= 2 && cl[k - 2].source == y.source) || (k + 1 < cl.size() && cl[k + 1].source == x.source)) continue;
        const double c = 0.5 * (x.s + y.s);
        if (c - (cuts.empty() ? 0.0 : cuts.back()) < kMinPiecePx || L - c < kMinPiecePx) continue;
        cuts.push_back(c);
      }
      if (!cuts.empty()) {
        ++cut_paths;
        const bool has_depth = path.depth.size() == path.points.size();
        for (size_t c = 0; c <= cuts.size(); ++c) {
          const double from = c == 0 ? 0.0 : cuts[c - 1], to = c < cuts.size() ? cuts[c] : L;
          Path piece;
          piece.kind = path.kind;
          piece.mesh = path.mesh;
          auto add = [&](double x) {
            const auto [j, f] = arc_place(S, x);
            piece.points.push_back(q[j - 1] + (q[j] - q[j - 1]) * f);
            if (has_depth) piece.depth.push_back(path.depth[j - 1] + (path.depth[j] - path.depth[j - 1]) * f);
          };
          add(from);
          for (size_t v = 0; v < q.size(); ++v)
            if (S[v] > from && S[v] < to) {
              piece.points.push_back(q[v]);
              if (has_depth) piece.depth.push_back(path.depth[v]);
            }
          add(to);
          std::vector<Claim> mine;
          for (Claim x : cl) {
            const bool in = (c == 0 || x.s >= from) && (c == cuts.size() || x.s < to);
            if (!in) continue;
            x.s -= from;
            x.path = uint32_t(out_paths.size());
            mine.push_back(x);
          }
          Line line{path_polyline(piece), {}};
          line.s = arc_lengths(line.q);
          out_paths.push_back(std::move(piece));
          out_lines.push_back(std::move(line));
          out_claims.push_back(std::move(mine));
        }
        continue;
      }
    }
    for (Claim& x : cl) x.path = uint32_t(out_paths.size());
    out_paths.push_back(std::move(path));
    out_lines.push_back(std::move(lines[i]));
    out_claims.push_back(std::move(cl));
  }
  paths = std::move(out_paths);
  lines = std::move(out_lines);
  claims = std::move(out_claims);
  return cut_paths;
}

// The centres a path keeps of its claims: the nearest first, each unless one kept is closer
// along the path than min_spacing; a centre on an open path kEndMarginPx inside its ends.
std::vector<double> kept_centres(std::vector<Claim> claims, const Path& path, double L, double min_spacing) {
  std::sort(claims.begin(), claims.end(), [](const Claim& x, const Claim& y) {
    return x.dist != y.dist ? x.dist < y.dist : x.s < y.s;
  });
  const double margin = path.closed ? 0.0 : std::min(kEndMarginPx, 0.5 * L);
  std::vector<double> kept;
  for (const Claim& c : claims) {
    const double at = c.beyond ? c.s : std::clamp(c.s, margin, L - margin);
    const bool crowded = std::any_of(kept.begin(), kept.end(), [&](double s) {
      const double d = std::abs(s - at);
      return (path.closed ? std::min(d, L - d) : d) < min_spacing;
    });
    if (!crowded) kept.push_back(at);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// An open path no centre reached takes on the pattern of the nearest centre beyond one of
// its ends, within kJoinShare × P of it: one of this frame (a line meeting another at a
// junction continues its dash there) or of the frame before (a line drawn where the frame
// before drew a gap keeps the gap), instead of starting a pattern of its own. Sets the
// centres of such paths (one each, beyond an end) and returns how many it set.
size_t join_centres(const std::vector<Path>& paths, const std::vector<Line>& lines,
                    const std::vector<Mark>& old, const PeriodOf& period_of,
                    std::vector<std::vector<double>>& centres) {
  std::vector<Mark> marks;
  for (uint32_t i = 0; i < paths.size(); ++i)
    for (double c : centres[i])
      if (c >= 0.0 && c <= lines[i].length())
        marks.push_back({point_on(lines[i].q, lines[i].s, c), paths[i].mesh, period_of(paths[i].mesh, paths[i].kind), i});
  for (Mark m : old) m.path = kNoPath, marks.push_back(m);
  if (marks.empty()) return 0;
  std::vector<glm::dvec2> at(marks.size());
  double longest_period = 0.0;
  for (size_t k = 0; k < marks.size(); ++k) at[k] = marks[k].p, longest_period = std::max(longest_period, marks[k].period);
  const SegmentGrid grid(at, at, kJoinShare * longest_period);
  size_t joined = 0;
  for (uint32_t i = 0; i < paths.size(); ++i) {
    const Path& path = paths[i];
    const double P = period_of(path.mesh, path.kind);
    if (!centres[i].empty() || path.closed || !(P > 0.0) || !(lines[i].length() > 0.0)) continue;
    const std::vector<glm::dvec2>& q = lines[i].q;
    double best = kJoinShare * P, best_s = 0.0;
    bool found = false;
    for (int end = 0; end < 2; ++end) {
      const glm::dvec2 e = end ? q.back() : q.front();
      const glm::dvec2 out = outward(q, end == 1);
      grid.near(e, [&](uint32_t k) {
        const Mark& m = marks[k];
        if (m.path == i || m.mesh != path.mesh || m.period != P) return;
        const double along = glm::dot(m.p - e, out);
        const double dist = glm::length(m.p - e);
        if (along < 0.0 || dist > best || (dist == best && found)) return;
        best = dist, found = true;
        best_s = end ? lines[i].length() + along : -along;
      });
    }
    if (found) centres[i] = {best_s}, ++joined;
  }
  return joined;
}

}  // namespace

CentrePhaseStats centre_phase(std::vector<Path>& paths, const std::vector<Path>& before,
                              const PeriodOf& style_period, const PeriodOf& half_of,
                              const ParticleOptions& opt) {
  CentrePhaseStats stats;
  const PeriodOf period_of = [&](uint32_t mesh, EdgeKind kind) {  // 0: not held here
    const double P = style_period(mesh, kind);
    return P >= kMinPeriodPx ? P : 0.0;
  };
  std::vector<Line> lines = periodic_lines(paths, period_of);
  const std::vector<Piece> pieces = line_pieces(paths, lines);
  if (pieces.empty() || before.empty()) return stats;
  std::vector<Mark> old;  // the centres of the frame before, each with the path that drew it
  for (uint32_t o = 0; o < before.size(); ++o) {
    const double P = period_of(before[o].mesh, before[o].kind);
    for (const PatternCentre& c : pattern_centres(before[o], P)) old.push_back({c.p, before[o].mesh, P, o, c.dir});
  }
  std::vector<std::vector<Claim>> claims = claim_centres(paths, pieces, old, period_of, opt);
  auto half = [&](const Path& path) {
    return std::max(0.0, std::min(half_of(path.mesh, path.kind), 0.5 * period_of(path.mesh, path.kind) - kMinGapPx));
  };
  auto min_spacing = [&](const Path& path) {
    return std::max(kMinSpacingShare * period_of(path.mesh, path.kind), 2.0 * half(path) + kMinGapPx);
  };
  stats.cut_paths = cut_where_patterns_meet(paths, lines, claims, period_of, min_spacing);
  std::vector<std::vector<double>> centres(paths.size());
  for (uint32_t i = 0; i < paths.size(); ++i) {
    if (claims[i].empty()) continue;
    const Path& path = paths[i];
    const double P = period_of(path.mesh, path.kind);
    const std::vector<double> kept = kept_centres(claims[i], path, lines[i].length(), min_spacing(path));
    for (double c : kept) stats.carried += c >= 0.0 && c <= lines[i].length();  // on the path
    centres[i] = filled(kept, lines[i].length(), path.closed, P, stats.inserted);
  }
  stats.joined = join_centres(paths, lines, old, period_of, centres);
  for (uint32_t i = 0; i < paths.size(); ++i) {
    if (centres[i].empty()) continue;
    Path& path = paths[i];
    const double P = period_of(path.mesh, path.kind);
    // Keep the numbers near the path's former phase, if any (only the phase modulo P is seen).
    const double base = path.phase.empty() ? 0.0 : std::round(path.phase.front() / P) * P;
    set_phase(path, lines[i], centres[i], base, P, half(path));
    ++stats.paths;
  }
  for (const Path& path : paths) {  // whole periods within each phased path's phase range
    const double P = period_of(path.mesh, path.kind);
    if (path.phase.empty() || !(P > 0.0)) continue;
    const double n = std::floor(path.phase.back() / P) - std::ceil(path.phase.front() / P) + (path.closed ? 0.0 : 1.0);
    stats.centres += size_t(std::max(0.0, n));
  }
  return stats;
}

}  // namespace inkline
