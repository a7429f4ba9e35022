#include "link/link_segments.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/math.h"
#include "core/tolerances.h"
#include "geom/predicates.h"
#include "link/assemble_paths.h"

namespace inkline {
namespace {

struct Link {
  SegmentEnd other;
  double theta_deg = 0.0;  // angle of this link
  double gap_px = 0.0;     // distance between the linked endpoints [output px]
  LinkVia via;             // point the path passes through next to this end, if any
  bool at_midpoint = false;  // overlapping ends: both move to their midpoint
};

class Linker {
 public:
  Linker(const std::vector<Segment>& segs, const MeshGeometry& g, const IdImage* img,
         const std::vector<FeatureEdge>& features, const LinkOptions& opt)
      : segs_(segs), g_(g), img_(img), features_(features), opt_(opt), links_(2 * segs.size()) {
    by_edge_.reserve(segs.size());
    for (size_t i = 0; i < segs.size(); ++i) by_edge_.emplace_back(segs[i].edge, int32_t(i));
    std::sort(by_edge_.begin(), by_edge_.end());
    vertex_slack_px_ = img_ ? tol::kLinkVertexSlackPx / std::min(img_->scale_x, img_->scale_y) : 0.0;
    overlap_limit_px_ = img_ ? std::min(tol::kLinkOverlapPx, tol::kLinkOverlapIdPx / std::min(img_->scale_x, img_->scale_y))
                             : tol::kLinkOverlapPx;
    const double max_rad = radians(opt_.max_angle_deg);
    tan_max_angle_ = max_rad > 0.0 && max_rad < 0.5 * kPi ? std::tan(max_rad) : 0.0;
    if (img_) index_features();
    else build_end_grid();
  }

  std::vector<Path> run() {
    for (size_t i = 0; i < segs_.size(); ++i)
      for (int e = 0; e < 2; ++e) try_end(int32_t(i), e);
    // Second chance for the divorced segments.
    for (int round = 0; round < opt_.second_chance_rounds && !divorced_.empty(); ++round) {
      std::vector<int32_t> list;
      std::swap(list, divorced_);
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      for (int32_t s : list)
        for (int e = 0; e < 2; ++e)
          if (links_[idx(s, e)].other.seg < 0) try_end(s, e);
    }
    std::vector<SegmentEnd> ends(links_.size());
    std::vector<LinkVia> via(links_.size());
    for (size_t i = 0; i < links_.size(); ++i) ends[i] = links_[i].other, via[i] = links_[i].via;
    // The segments as assembled: overlapping linked ends moved to their midpoint (the
    // neighbour lists are not needed any more and are not copied).
    std::vector<Segment> met(segs_.size());
    for (size_t i = 0; i < segs_.size(); ++i) {
      const Segment& S = segs_[i];
      Segment& M = met[i];
      M.a = S.a, M.b = S.b, M.za = S.za, M.zb = S.zb, M.ta = S.ta, M.tb = S.tb;
      M.edge = S.edge, M.kind = S.kind;
    }
    for (size_t i = 0; i < links_.size(); ++i) {
      const Link& l = links_[i];
      if (l.other.seg < 0 || !l.at_midpoint) continue;
      const glm::dvec2 mid = (end(int32_t(i / 2), int(i % 2)) + end(l.other.seg, l.other.end)) * 0.5;
      move_segment_end(met[i / 2], int(i % 2), mid);
    }
    return assemble_paths(met, ends, g_.edge_mesh, via);
  }

 private:
  static size_t idx(int32_t s, int e) { return 2 * size_t(s) + size_t(e); }
  glm::dvec2 end(int32_t s, int e) const { return e == 0 ? segs_[size_t(s)].a : segs_[size_t(s)].b; }

  // The segments of each feature's edge: a range of by_edge_, found once per frame rather
  // than once per end and edge seen around it.
  void index_features() {
    feature_segs_.resize(features_.size());
    const auto by_edge = [](const std::pair<uint32_t, int32_t>& x, const std::pair<uint32_t, int32_t>& y) {
      return x.first < y.first;
    };
    for (size_t k = 0; k < features_.size(); ++k) {
      const auto [lo, hi] = std::equal_range(by_edge_.begin(), by_edge_.end(),
                                             std::make_pair(features_[k].edge, int32_t(0)), by_edge);
      feature_segs_[k] = {uint32_t(lo - by_edge_.begin()), uint32_t(hi - by_edge_.begin())};
    }
  }

  // Candidates near end e of s, each checked with CHECK-MATCH: the segments of the feature
  // edges seen in the window around it, edge by edge in the order of their indices.
  void try_end(int32_t s, int e) {
    if (!img_) return try_end_by_grid(s, e);
    const IdImage& img = *img_;
    const glm::dvec2 p = end(s, e);
    const int cx = int(std::floor(p.x * img.scale_x)), cy = int(std::floor(p.y * img.scale_y));
    // n × n, widened to reach Dmax: with n = 3 the window reaches only ±1 px, short of ends
    // Dmax = 2 px away that CHECK-MATCH would accept.
    const int half = std::max(opt_.search_px / 2,
                              int(std::ceil(opt_.max_gap_px * std::max(img.scale_x, img.scale_y))));
    // The window within the image (the pixels outside it are background).
    const int x0 = std::max(cx - half, 0), x1 = std::min(cx + half, img.width - 1);
    const int y0 = std::max(cy - half, 0), y1 = std::min(cy + half, img.height - 1);
    seen_.clear();  // (edge, feature)
    const uint32_t n_features = uint32_t(features_.size());
    for (int y = y0; y <= y1; ++y) {
      const uint32_t* row = img.ids.data() + size_t(y) * size_t(img.width);
      uint32_t last = IdImage::kBackground;
      for (int x = x0; x <= x1; ++x) {
        const uint32_t id = row[x];
        if (id == last) continue;  // a line's run of pixels: one look
        last = id;
        if (!img.is_feature(id)) continue;
        const uint32_t k = img.feature_index(id);
        if (k < n_features) seen_.emplace_back(features_[k].edge, k);
      }
    }
    std::sort(seen_.begin(), seen_.end());
    uint32_t previous_edge = 0;
    for (size_t c = 0; c < seen_.size(); ++c) {
      const auto [edge, k] = seen_[c];
      if (c > 0 && edge == previous_edge) continue;
      previous_edge = edge;
      for (uint32_t j = feature_segs_[k].first; j < feature_segs_[k].second; ++j) {
        const int32_t n = by_edge_[j].second;
        if (n == s) continue;
        const int f = glm::length(end(n, 0) - p) <= glm::length(end(n, 1) - p) ? 0 : 1;
        check_match(s, e, n, f);
      }
    }
  }

  // Without an ID image: segment ends hashed into square cells of side max_gap_px.
  void build_end_grid() {
    cell_ = std::max(opt_.max_gap_px, 1.0);  // >= the gap: the 3 x 3 cells around an end hold every end near it
    for (size_t i = 0; i < segs_.size(); ++i)
      for (int e = 0; e < 2; ++e) grid_.emplace_back(cell_key(end(int32_t(i), e)), int32_t(i));
    std::sort(grid_.begin(), grid_.end());
  }
  std::pair<int64_t, int64_t> cell_of(glm::dvec2 p) const {
    return {int64_t(std::floor(p.x / cell_)), int64_t(std::floor(p.y / cell_))};
  }
  uint64_t cell_key(glm::dvec2 p) const {
    const auto [x, y] = cell_of(p);
    return (uint64_t(uint32_t(int32_t(x))) << 32) | uint64_t(uint32_t(int32_t(y)));
  }
  void try_end_by_grid(int32_t s, int e) {
    const glm::dvec2 p = end(s, e);
    const auto [cx, cy] = cell_of(p);
    cands_.clear();
    for (int64_t y = cy - 1; y <= cy + 1; ++y)
      for (int64_t x = cx - 1; x <= cx + 1; ++x) {
        const uint64_t key = (uint64_t(uint32_t(int32_t(x))) << 32) | uint64_t(uint32_t(int32_t(y)));
        auto it = std::lower_bound(grid_.begin(), grid_.end(), std::make_pair(key, int32_t(0)));
        for (; it != grid_.end() && it->first == key; ++it)
          if (it->second != s) cands_.push_back(it->second);
      }
    std::sort(cands_.begin(), cands_.end());
    cands_.erase(std::unique(cands_.begin(), cands_.end()), cands_.end());
    for (int32_t n : cands_) {
      const int f = glm::length(end(n, 0) - p) <= glm::length(end(n, 1) - p) ? 0 : 1;
      check_match(s, e, n, f);
    }
  }

  uint32_t mesh_of(int32_t s) const {
    const uint32_t edge = segs_[size_t(s)].edge;
    return edge < g_.edge_mesh.size() ? g_.edge_mesh[edge] : 0;
  }

  // Where end e of s would reach the end of its edge: the point at edge parameter 0 (e = 0)
  // or 1 (e = 1) on the segment's line, by the segment's own t (affine in image space: the
  // perspective error over the slack is far below a pixel). False when s's parameters are
  // degenerate or that point lies more than the slack beyond the end.
  bool edge_end(int32_t s, int e, glm::dvec2& point, double& depth) const {
    const Segment& S = segs_[size_t(s)];
    const double dt = S.tb - S.ta;
    if (!(dt > 0.0)) return false;
    const double t_end = e == 0 ? 0.0 : 1.0;
    if ((e == 0 ? S.ta : S.tb) == t_end) {  // the segment reaches its edge's end
      point = end(s, e);
      depth = e == 0 ? S.za : S.zb;
      return true;
    }
    const double u = (t_end - S.ta) / dt;  // along a -> b
    point = S.a + (S.b - S.a) * u;
    depth = S.za + (S.zb - S.za) * u;
    return glm::length(point - end(s, e)) <= vertex_slack_px_;
  }

  // Departure from Figure 5 (docs/pipeline.md, "Linking"): a segment's end may also be
  // taken at its edge's end when the visible run stops at most tol::kLinkVertexSlackPx
  // short of it (the ID image's lines drop pixels at their ends, the visibility scan misses
  // a few, and a tiny feature edge between two may show none). D is the smallest distance
  // between the ends so taken whose segments, so extended, do not overlap, and the path
  // passes through the extended ends. Two ends at one shared mesh vertex meet there (D = 0).
  struct Meeting {
    double gap = 0.0;
    LinkVia at_s, at_n;  // points the path passes through after end e of s, before end f of n
  };
  Meeting meeting(int32_t s, int e, int32_t n, int f) const {
    const Segment& S = segs_[size_t(s)];
    const Segment& N = segs_[size_t(n)];
    const glm::dvec2 p = end(s, e), q = end(n, f);
    Meeting best;
    best.gap = glm::length(q - p);
    if (vertex_slack_px_ <= 0.0 || best.gap == 0.0) return best;
    LinkVia xs, xn;  // extended ends
    const bool reach_s = edge_end(s, e, xs.point, xs.depth);
    const bool reach_n = edge_end(n, f, xn.point, xn.depth);
    xs.has_via = reach_s && xs.point != p;
    xn.has_via = reach_n && xn.point != q;
    if (reach_s && reach_n && S.edge != N.edge && S.edge < g_.edges.size() && N.edge < g_.edges.size()) {
      const MeshEdge& es = g_.edges[S.edge];
      const MeshEdge& en = g_.edges[N.edge];
      if ((e == 0 ? es.v0 : es.v1) == (f == 0 ? en.v0 : en.v1)) {
        // One vertex, as seen from the segment stopping nearer to it (none needed when
        // that one reaches it), so the path never steps back.
        best.gap = 0.0;
        if (glm::length(xs.point - p) <= glm::length(xn.point - q)) best.at_s = xs;
        else best.at_n = xn;
        return best;
      }
    }
    const glm::dvec2 s_far = end(s, 1 - e), n_far = end(n, 1 - f);
    for (int use_s = 0; use_s < 2; ++use_s)
      for (int use_n = 0; use_n < 2; ++use_n) {
        if ((use_s && !xs.has_via) || (use_n && !xn.has_via) || (!use_s && !use_n)) continue;
        const glm::dvec2 x = use_s ? xs.point : p, y = use_n ? xn.point : q;
        if (geom::projects_strictly_inside(y, s_far, x) || geom::projects_strictly_inside(x, y, n_far))
          continue;  // the extended segments overlap
        const double gap = glm::length(y - x);
        if (gap >= best.gap) continue;
        best.gap = gap;
        best.at_s = use_s ? xs : LinkVia{};
        best.at_n = use_n ? xn : LinkVia{};
      }
    return best;
  }

  // Figure 5's "θ <= angle of the current neighbour", with the tie the paper leaves open
  // broken by the gap: among equally aligned candidates the nearer one wins, so a chain of
  // collinear pieces (one edge's visible runs) links piece to piece instead of skipping a
  // short piece lying in the gap, which would be left as a path of its own. Angles less than
  // opt.merge_angle_deg apart (§5.2's "nearly parallel") count as equal: a piece of another
  // edge lying in the gap between two runs of one edge (θ = 0) is aligned with them to within
  // the pixel grid, and skipping it drew it twice. A candidate neither better aligned nor
  // nearer than the current neighbour does not replace it.
  bool beats(double theta, double gap, const Link& cur) const {
    if (std::fabs(theta - cur.theta_deg) < opt_.merge_angle_deg)
      return gap < cur.gap_px || (gap == cur.gap_px && theta < cur.theta_deg);
    return theta < cur.theta_deg;
  }

  // How far the ends p (of S, left in direction u) and q (of N, entered in direction v)
  // overlap [output px]: 0 when neither projects strictly inside the other segment (exact
  // predicate), else the larger distance by which one lies behind the other along it;
  // infinite for a zero-length direction.
  static double overlap_px(glm::dvec2 p, const Segment& S, glm::dvec2 u, glm::dvec2 q,
                           const Segment& N, glm::dvec2 v) {
    const bool q_inside = geom::projects_strictly_inside(q, S.a, S.b);
    const bool p_inside = geom::projects_strictly_inside(p, N.a, N.b);
    if (!q_inside && !p_inside) return 0.0;
    const double lu = glm::length(u), lv = glm::length(v);
    if (!(lu > 0.0) || !(lv > 0.0)) return INFINITY;
    return std::max(q_inside ? glm::dot(p - q, u) / lu : 0.0, p_inside ? glm::dot(p - q, v) / lv : 0.0);
  }

  // Whether the angle between u and v is clearly θmax or more, decided without atan2:
  // cross > dot · tan θmax, with a relative margin (tol::kLinkTurnMarginRel) far above
  // atan2's error, so that every pair atan2 puts below θmax passes on to it.
  bool turns_too_far(glm::dvec2 u, glm::dvec2 v) const {
    if (!(tan_max_angle_ > 0.0)) return false;  // θmax of 90° or more: atan2 decides
    const double cross = std::fabs(u.x * v.y - u.y * v.x), dot = glm::dot(u, v);
    return dot <= 0.0 ? cross > 0.0 || dot < 0.0 : cross > dot * tan_max_angle_ * (1.0 + tol::kLinkTurnMarginRel);
  }

  // Figure 5, for end e of s and end f of n.
  void check_match(int32_t s, int e, int32_t n, int f) {
    if (links_[idx(s, 0)].other.seg == n || links_[idx(s, 1)].other.seg == n) return;
    if (mesh_of(s) != mesh_of(n)) return;
    const Segment& S = segs_[size_t(s)];
    const Segment& N = segs_[size_t(n)];
    if (!opt_.join_kinds && S.kind != N.kind) return;
    // Directions of travel: out of s through e, into n through f.
    const glm::dvec2 u = e == 1 ? S.b - S.a : S.a - S.b;
    const glm::dvec2 v = f == 0 ? N.b - N.a : N.a - N.b;
    // Two visible runs of one edge lie on its one image-space line: their angle is 0 by
    // construction (computing it from the rounded endpoints gives noise of ~1e-6°, which
    // would decide between equally aligned candidates at random).
    const bool one_line = S.edge == N.edge && glm::dot(u, v) > 0.0;
    if (!one_line && turns_too_far(u, v)) return;
    const double theta = one_line ? 0.0 : angle_between_deg(u, v);
    if (theta >= opt_.max_angle_deg) return;
    const glm::dvec2 p = end(s, e), q = end(n, f);
    // Departure (docs/pipeline.md, "Linking"): ends overlapping by at most
    // tol::kLinkOverlapPx (and tol::kLinkOverlapIdPx) along the other segment are linked through their midpoint, which
    // replaces both (Figure 4a's merge, for pairs that are not nearly parallel); a larger
    // overlap is rejected, as Figure 5 rejects any.
    const double overlap = overlap_px(p, S, u, q, N, v);
    if (overlap > overlap_limit_px_) return;
    const bool at_midpoint = overlap > 0.0;
    const Meeting m = at_midpoint ? Meeting{glm::length(q - p), {}, {}} : meeting(s, e, n, f);
    const double gap = m.gap;
    if (gap > opt_.max_gap_px) return;
    // Departure (docs/pipeline.md, "Linking"): the piece joining the two ends is part of the
    // path too; when it is long enough to show, it must turn less than θmax out of s and
    // into n, as the segments must from each other (else two parallel runs side by side
    // link into a staircase).
    if (!at_midpoint) {
      const glm::dvec2 from = m.at_s.has_via ? m.at_s.point : p, to = m.at_n.has_via ? m.at_n.point : q;
      if (glm::length(to - from) > tol::kLinkBridgeFreePx &&
          (angle_between_deg(u, to - from) >= opt_.max_angle_deg || angle_between_deg(to - from, v) >= opt_.max_angle_deg))
        return;
    }
    const Link& ls = links_[idx(s, e)];
    const Link& ln = links_[idx(n, f)];
    if (ls.other.seg >= 0 && !beats(theta, gap, ls)) return;
    if (ln.other.seg >= 0 && !beats(theta, gap, ln)) return;
    unlink(s, e);
    unlink(n, f);
    links_[idx(s, e)] = {{n, uint8_t(f)}, theta, gap, m.at_s, at_midpoint};
    links_[idx(n, f)] = {{s, uint8_t(e)}, theta, gap, m.at_n, at_midpoint};
  }

  // Drops the link at end e of s, if any; its partner is divorced.
  void unlink(int32_t s, int e) {
    Link& l = links_[idx(s, e)];
    if (l.other.seg < 0) return;
    links_[idx(l.other.seg, l.other.end)] = Link{};
    divorced_.push_back(l.other.seg);
    l = Link{};
  }

  const std::vector<Segment>& segs_;
  const MeshGeometry& g_;
  const IdImage* img_;
  const std::vector<FeatureEdge>& features_;
  const LinkOptions& opt_;
  std::vector<Link> links_;
  std::vector<std::pair<uint32_t, int32_t>> by_edge_;  // (edge, segment), sorted
  std::vector<int32_t> divorced_;
  std::vector<std::pair<uint32_t, uint32_t>> feature_segs_;  // per feature: its segments in by_edge_ [first, last)
  std::vector<std::pair<uint32_t, uint32_t>> seen_;  // scratch: (edge, feature) seen around one end
  double cell_ = 1.0;            // end grid cell side [output px] (no ID image)
  double vertex_slack_px_ = 0.0;
  double tan_max_angle_ = 0.0;     // tan θmax, 0 when θmax is not below 90°
  double overlap_limit_px_ = 0.0;  // tol::kLinkOverlapPx, at most tol::kLinkOverlapIdPx [output px]  // tol::kLinkVertexSlackPx in output px (0: no ID image)
  std::vector<std::pair<uint64_t, int32_t>> grid_;  // (cell key, segment), sorted
  std::vector<int32_t> cands_;   // scratch: candidate segments of one end (no ID image)
};

}  // namespace

std::vector<Path> link_segments(const std::vector<Segment>& segments, const MeshGeometry& g,
                                const IdImage* img, const std::vector<FeatureEdge>& features,
                                const LinkOptions& opt) {
  return Linker(segments, g, img, features, opt).run();
}

}  // namespace inkline
