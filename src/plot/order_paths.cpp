#include "plot/order_paths.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/tolerances.h"
#include "plot/segment_grid.h"

namespace inkline::plot {
namespace {

double dist(glm::dvec2 a, glm::dvec2 b) { return distance(a, b); }

// Or-opt moves runs of up to this many consecutive paths.
constexpr size_t kOrOptRun = 3;

// The ends of the paths (end e = 2 × path + 0 for the first point, + 1 for the last) in a
// grid, for nearest-end searches; ends can be taken out (a path once drawn).
class EndGrid {
 public:
  EndGrid(const std::vector<glm::dvec2>& pts, glm::dvec2 home) : pts_(pts), alive_(pts.size(), true) {
    alive_count_ = pts.size();
    build(home);
  }

  void remove(uint32_t e) {
    if (alive_[e]) alive_[e] = false, --alive_count_;
  }
  size_t alive() const { return alive_count_; }

  // The nearest alive end to p (ties: the lower index), or -1 when none; skip: an end not wanted.
  int64_t nearest(glm::dvec2 p) {
    if (alive_count_ == 0) return -1;
    if (alive_count_ * 4 < built_count_) build(p);  // the grid thinned out: coarser cells
    const glm::ivec2 c = grid_.cell_of(p);
    int64_t best = -1;
    double best_d = INFINITY;
    const int max_r = std::max(grid_.side_x, grid_.side_y);
    for (int r = 0; r <= max_r; ++r) {
      ring(c, r, [&](uint32_t e) {
        if (!alive_[e]) return;
        const double d = dist(p, pts_[e]);
        if (best < 0 || d < best_d || (d == best_d && int64_t(e) < best)) best_d = d, best = e;
      });
      if (best >= 0 && best_d <= double(r) * grid_.cell) break;
    }
    return best;
  }

  // Up to k nearest ends to p, all ends (alive or not), leaving out those of path `own`.
  std::vector<uint32_t> k_nearest(glm::dvec2 p, int k, int64_t own) const {
    std::vector<std::pair<double, uint32_t>> found;
    const glm::ivec2 c = grid_.cell_of(p);
    const int max_r = std::max(grid_.side_x, grid_.side_y);
    for (int r = 0; r <= max_r; ++r) {
      ring(c, r, [&](uint32_t e) {
        if (int64_t(e / 2) != own) found.push_back({dist(p, pts_[e]), e});
      });
      if (found.size() + 2 >= pts_.size()) break;  // every other end found
      if (int(found.size()) >= k) {
        std::nth_element(found.begin(), found.begin() + (k - 1), found.end());
        if (found[size_t(k - 1)].first <= double(r) * grid_.cell) break;
      }
    }
    std::sort(found.begin(), found.end());
    std::vector<uint32_t> out;
    for (size_t i = 0; i < found.size() && int(i) < k; ++i) out.push_back(found[i].second);
    return out;
  }

 private:
  void build(glm::dvec2 extra) {
    glm::dvec2 lo = extra, hi = extra;
    size_t n = 0;
    for (size_t e = 0; e < pts_.size(); ++e)
      if (alive_[e]) lo = glm::min(lo, pts_[e]), hi = glm::max(hi, pts_[e]), ++n;
    const glm::dvec2 ext = hi - lo;
    const double area = std::max(ext.x, 1e-300) * std::max(ext.y, 1e-300);
    double cell = std::sqrt(area / std::max<double>(double(n) / 2.0, 1.0));
    // About √n cells a side at most, so that a ring search over sparse ends stays short.
    cell = std::max(cell, std::max(ext.x, ext.y) / (std::sqrt(double(n)) + 1.0));
    if (!(cell > 0.0) || !std::isfinite(cell)) cell = std::max(std::max(ext.x, ext.y), 1.0);
    grid_ = GridFrame::over(lo, hi, cell);
    cells_.assign(size_t(grid_.side_x) * size_t(grid_.side_y), {});
    for (size_t e = 0; e < pts_.size(); ++e)
      if (alive_[e]) cells_[size_t(grid_.key(grid_.cell_of(pts_[e])))].push_back(uint32_t(e));
    built_count_ = n;
  }

  template <class F>
  void ring(glm::ivec2 c, int r, F&& f) const {
    auto visit = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= grid_.side_x || y >= grid_.side_y) return;
      for (uint32_t e : cells_[size_t(grid_.key({x, y}))]) f(e);
    };
    if (r == 0) return visit(c.x, c.y);
    for (int x = c.x - r; x <= c.x + r; ++x) visit(x, c.y - r), visit(x, c.y + r);
    for (int y = c.y - r + 1; y <= c.y + r - 1; ++y) visit(c.x - r, y), visit(c.x + r, y);
  }

  const std::vector<glm::dvec2>& pts_;
  std::vector<bool> alive_;
  size_t alive_count_ = 0, built_count_ = 0;
  GridFrame grid_;
  std::vector<std::vector<uint32_t>> cells_;
};

// A tour: at each position the end the pen enters its path by (the other end is its exit).
struct Tour {
  const std::vector<glm::dvec2>& pt;
  glm::dvec2 home;
  std::vector<uint32_t> at;   // entry end per position
  std::vector<uint32_t> pos;  // position per path

  size_t n() const { return at.size(); }
  glm::dvec2 s(size_t k) const { return pt[at[k]]; }
  glm::dvec2 e(size_t k) const { return pt[at[k] ^ 1u]; }
  glm::dvec2 exit_before(size_t k) const { return k == 0 ? home : e(k - 1); }
  void index(size_t from, size_t to) {
    for (size_t k = from; k <= to && k < at.size(); ++k) pos[at[k] / 2] = uint32_t(k);
  }
  double length() const {
    double t = 0.0;
    for (size_t k = 0; k < n(); ++k) t += dist(exit_before(k), s(k));
    return t;
  }

  // 2-opt: the change of length when positions i..j are reversed (each path turned round).
  double two_opt_delta(size_t i, size_t j) const {
    const glm::dvec2 E = exit_before(i);
    double d = dist(E, e(j)) - dist(E, s(i));
    if (j + 1 < n()) d += dist(s(i), s(j + 1)) - dist(e(j), s(j + 1));
    return d;
  }
  void two_opt(size_t i, size_t j) {
    std::reverse(at.begin() + ptrdiff_t(i), at.begin() + ptrdiff_t(j) + 1);
    for (size_t k = i; k <= j; ++k) at[k] ^= 1u;
    index(i, j);
  }

  // Or-opt: the change of length when the run of paths at k .. k + len - 1 is moved to follow
  // position m (m = -1: first; m outside k - 1 .. k + len - 1), reversed or not.
  double move_delta(size_t k, size_t len, int64_t m, bool reversed) const {
    const size_t last = k + len - 1;
    const glm::dvec2 E = exit_before(k);
    double d = -dist(E, s(k));
    if (last + 1 < n()) d += dist(E, s(last + 1)) - dist(e(last), s(last + 1));
    const glm::dvec2 A = m < 0 ? home : e(size_t(m));
    const size_t succ = size_t(m + 1);
    d += dist(A, reversed ? e(last) : s(k));
    if (succ < n()) d += dist(reversed ? s(k) : e(last), s(succ)) - dist(A, s(succ));
    return d;
  }
  void move(size_t k, size_t len, int64_t m, bool reversed) {
    std::vector<uint32_t> run(at.begin() + ptrdiff_t(k), at.begin() + ptrdiff_t(k + len));
    if (reversed) {
      std::reverse(run.begin(), run.end());
      for (uint32_t& x : run) x ^= 1u;
    }
    at.erase(at.begin() + ptrdiff_t(k), at.begin() + ptrdiff_t(k + len));
    const size_t to = m < int64_t(k) ? size_t(m + 1) : size_t(m) + 1 - len;  // the run's first slot
    at.insert(at.begin() + ptrdiff_t(to), run.begin(), run.end());
    index(std::min(k, to), std::max(k, to) + len - 1);
  }
};

}  // namespace

double pen_up_px(const std::vector<Polyline>& paths, glm::dvec2 home) {
  double t = 0.0;
  glm::dvec2 pen = home;
  for (const Polyline& p : paths) {
    if (p.empty()) continue;
    t += dist(pen, p.front());
    pen = p.back();
  }
  return t;
}

Ordered order_paths(const std::vector<Polyline>& paths_in, glm::dvec2 home, const OrderOptions& opt) {
  Ordered out;
  std::vector<Polyline> paths;
  for (const Polyline& p : paths_in)
    if (!p.empty()) paths.push_back(p);
  const size_t n = paths.size();
  out.travel_before_px = pen_up_px(paths, home);
  if (n == 0) return out;
  std::vector<glm::dvec2> pt(2 * n);
  for (size_t i = 0; i < n; ++i) pt[2 * i] = paths[i].front(), pt[2 * i + 1] = paths[i].back();

  // Greedy nearest neighbour.
  EndGrid grid(pt, home);
  Tour tour{pt, home, {}, std::vector<uint32_t>(n)};
  tour.at.reserve(n);
  glm::dvec2 pen = home;
  while (grid.alive() > 0) {
    const uint32_t e = uint32_t(grid.nearest(pen));
    grid.remove(e), grid.remove(e ^ 1u);
    tour.at.push_back(e);
    pen = pt[e ^ 1u];
  }
  tour.index(0, n - 1);
  out.travel_greedy_px = tour.length();

  // Improvement: 2-opt and Or-opt over neighbour lists.
  const EndGrid all(pt, home);
  const int k = std::max(1, opt.neighbours);
  std::vector<std::vector<uint32_t>> near(2 * n);
  for (uint32_t e = 0; e < 2 * n; ++e) near[e] = all.k_nearest(pt[e], k, e / 2);
  const std::vector<uint32_t> near_home = all.k_nearest(home, k, -1);
  // Don't-look bits: a queue of the paths to look at, at first every path in order; a move
  // queues the paths at the ends of the edges it changed. At most opt.passes × n looks.
  std::vector<uint32_t> queue;
  std::vector<bool> queued(n, false);
  size_t head = 0;
  auto wake = [&](int64_t k) {
    if (k < 0 || k >= int64_t(n)) return;
    const uint32_t path = tour.at[size_t(k)] / 2;
    if (!queued[path]) queued[path] = true, queue.push_back(path);
  };
  const size_t budget = size_t(std::max(0, opt.passes)) * n;
  size_t looks = 0;
  size_t moves = 0, moves_at_refill = 0;
  bool refilled = false;
  while (looks < budget) {
    if (head == queue.size()) {  // the queue ran dry: every path again, unless that found nothing
      if (refilled && moves == moves_at_refill) break;
      refilled = true, moves_at_refill = moves;
      queue.clear(), head = 0;
      for (uint32_t e : tour.at) queue.push_back(e / 2), queued[e / 2] = true;
    }
    const uint32_t path = queue[head++];
    queued[path] = false;
    ++looks;
    const size_t p = tour.pos[path];
    // 2-opt with p at either end of the run reversed.
    double best = -tol::kPlotMinGainPx;
    size_t bi = 0, bj = 0;
    auto consider = [&](size_t i, size_t j) {
      if (i > j || j >= n) return;
      const double d = tour.two_opt_delta(i, j);
      if (d < best) best = d, bi = i, bj = j;
    };
    // New edge from the exit before p to the exit of a later path (reverse p .. that one).
    for (uint32_t c : p == 0 ? near_home : near[tour.at[p - 1] ^ 1u]) {
      const size_t q = tour.pos[c / 2];
      if (q >= p && tour.at[q] == (c ^ 1u)) consider(p, q);
    }
    // New edge from p's entry to the entry of a later path (reverse p .. the one before it).
    for (uint32_t c : near[tour.at[p]]) {
      const size_t q = tour.pos[c / 2];
      if (q > p && tour.at[q] == c) consider(p, q - 1);
    }
    // The same with p last in the run: its exit to an earlier exit, or ...
    for (uint32_t c : near[tour.at[p] ^ 1u]) {
      const size_t q = tour.pos[c / 2];
      if (q < p && tour.at[q] == (c ^ 1u)) consider(q + 1, p);
    }
    if (p + 1 < n)  // ... the next entry from an earlier entry
      for (uint32_t c : near[tour.at[p + 1]]) {
        const size_t q = tour.pos[c / 2];
        if (q <= p && tour.at[q] == c) consider(q, p);
      }
    consider(p, p);  // p turned round
    // Or-opt: the run of 1 to kOrOptRun paths from p moved to follow another path, either way round.
    double best_move = -tol::kPlotMinGainPx;
    int64_t bm = 0;
    size_t blen = 1;
    bool brev = false;
    for (size_t len = 1; len <= kOrOptRun && p + len <= n; ++len) {
      const size_t last = p + len - 1;
      auto consider_move = [&](int64_t m) {
        if ((m >= int64_t(p) - 1 && m <= int64_t(last)) || m < -1 || m >= int64_t(n)) return;
        for (bool rev : {false, true}) {
          const double d = tour.move_delta(p, len, m, rev);
          if (d < best_move) best_move = d, bm = m, blen = len, brev = rev;
        }
      };
      for (uint32_t end : {tour.at[p], tour.at[last] ^ 1u})
        for (uint32_t c : near[end]) {
          const int64_t q = tour.pos[c / 2];
          consider_move(tour.at[size_t(q)] == (c ^ 1u) ? q : q - 1);  // follow q, or precede it
        }
    }
    if (best_move < best && best_move < -tol::kPlotMinGainPx) {
      const int64_t to = bm < int64_t(p) ? bm + 1 : bm + 1 - int64_t(blen);  // the run's first slot after
      tour.move(p, blen, bm, brev);
      ++moves;
      for (int64_t k : {int64_t(p) - 1, int64_t(p), to - 1, to, to + int64_t(blen) - 1, to + int64_t(blen)}) wake(k);
    } else if (best < -tol::kPlotMinGainPx) {
      tour.two_opt(bi, bj);
      ++moves;
      for (int64_t k : {int64_t(bi) - 1, int64_t(bi), int64_t(bj), int64_t(bj) + 1}) wake(k);
    }
  }
  out.passes = int((looks + n - 1) / n);
  out.travel_px = tour.length();

  if (out.travel_px <= out.travel_before_px) {
    out.paths.reserve(n);
    for (uint32_t e : tour.at) {
      Polyline p = std::move(paths[e / 2]);
      if (e % 2 == 1) std::reverse(p.begin(), p.end());
      out.paths.push_back(std::move(p));
    }
  } else {  // the order given was shorter (never seen; kept for the guarantee)
    out.travel_px = out.travel_before_px;
    out.paths = std::move(paths);
  }
  return out;
}

}  // namespace inkline::plot
