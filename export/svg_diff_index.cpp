#include "export/svg_diff_index.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "core/math.h"

namespace inkline::diff_detail {
namespace {

double cross(glm::dvec2 u, glm::dvec2 v) { return u.x * v.y - u.y * v.x; }

// Deeper than any tree of 2^32 segments (median splits, kLeaf per leaf).
constexpr int kMaxTreeDepth = 64;
// A hint brings in the segments this far from it in tree order (its leaf, its neighbours').
constexpr uint32_t kHintReach = 3;

uint64_t mix(uint64_t h) {  // SplitMix64's finalizer
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

uint64_t bits(double v) {
  if (v == 0.0) v = 0.0;  // -0 hashes as 0, as it compares
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

uint64_t hash(const Seg& s) {
  return mix(bits(s.a.x) ^ mix(bits(s.a.y) ^ mix(bits(s.b.x) ^ mix(bits(s.b.y)))));
}

}  // namespace

Seg make_seg(glm::dvec2 p, glm::dvec2 q) {
  return (q.x < p.x || (q.x == p.x && q.y < p.y)) ? Seg{q, p} : Seg{p, q};
}

double distance(glm::dvec2 p, const Seg& s) { return distance_to_segment(p, s.a, s.b); }

glm::dvec2 within_interval(const Seg& s, const Seg& target, double r) {
  const glm::dvec2 v = s.b - s.a;
  const double vv = glm::dot(v, v);
  if (vv == 0.0) return distance(s.a, target) <= r ? glm::dvec2(0, 1) : glm::dvec2(1, 0);
  double lo = INFINITY, hi = -INFINITY;
  auto disk = [&](glm::dvec2 c) {  // |s.a - c + t v| ≤ r, the discriminant without cancellation
    const glm::dvec2 w = s.a - c;
    const double cw = cross(w, v), disc = vv * r * r - cw * cw;
    if (disc < 0.0) return;
    const double tc = -glm::dot(w, v) / vv, h = std::sqrt(disc) / vv;
    lo = std::min(lo, tc - h);
    hi = std::max(hi, tc + h);
  };
  disk(target.a);
  const glm::dvec2 e = target.b - target.a;
  const double ee = glm::dot(e, e);
  if (ee == 0.0) return {lo, hi};
  disk(target.b);
  const double len = std::sqrt(ee);
  const glm::dvec2 u = e / len, n(-u.y, u.x), w = s.a - target.a;
  double t0 = -INFINITY, t1 = INFINITY;
  auto slab = [&](double c0, double c1, double min, double max) {  // min ≤ c0 + t c1 ≤ max
    if (c1 == 0.0) {
      if (c0 < min || c0 > max) t0 = INFINITY;
      return;
    }
    const double ta = (min - c0) / c1, tb = (max - c0) / c1;
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  };
  slab(glm::dot(w, u), glm::dot(v, u), 0.0, len);
  slab(glm::dot(w, n), glm::dot(v, n), -r, r);
  if (t0 <= t1) {
    lo = std::min(lo, t0);
    hi = std::max(hi, t1);
  }
  return {lo, hi};
}

size_t SegmentIndex::slot(const Seg& s, const std::vector<Seg>& segs) const {
  const size_t mask = slots_.size() - 1;
  size_t i = hash(s) & mask;
  while (slots_[i] != 0 && !(segs[slots_[i] - 1] == s)) i = (i + 1) & mask;
  return i;
}

SegmentIndex::SegmentIndex(std::vector<Seg> segs) {
  // Duplicates merged through the hash table, in place (first occurrence first).
  size_t cap = 16;
  while (cap < 2 * segs.size()) cap *= 2;
  slots_.assign(cap, 0);
  size_t kept = 0;
  for (size_t j = 0; j < segs.size(); ++j) {
    const Seg s = segs[j];
    const size_t i = slot(s, segs);
    if (slots_[i] != 0) {
      ++count_[slots_[i] - 1];
    } else {
      segs[kept++] = s;
      count_.push_back(1);
      slots_[i] = uint32_t(kept);
    }
  }
  segs.resize(kept);
  std::vector<Seg>& unique = segs;
  const auto n = uint32_t(unique.size());
  // Median splits along the wider side of the centres' box, built with an explicit stack on
  // the segments' own boxes (their centres are the segments' midpoints): the first child is
  // made right after its parent, the second's index noted when made.
  struct Item {
    glm::dvec2 lo, hi;
    uint32_t k;
  };
  std::vector<Item> items(n);
  for (uint32_t k = 0; k < n; ++k)
    items[k] = {glm::min(unique[k].a, unique[k].b), glm::max(unique[k].a, unique[k].b), k};
  struct Task {
    uint32_t begin, end, parent;
    bool second;
  };
  std::vector<Task> tasks;
  if (n > 0) tasks.push_back({0, n, 0, false});
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    const auto idx = uint32_t(nodes_.size());
    if (t.second) nodes_[t.parent].right = idx;
    Node node{glm::dvec2(INFINITY), glm::dvec2(-INFINITY), t.begin, t.end};
    glm::dvec2 clo(INFINITY), chi(-INFINITY);
    for (uint32_t i = t.begin; i < t.end; ++i) {
      node.lo = glm::min(node.lo, items[i].lo);
      node.hi = glm::max(node.hi, items[i].hi);
      clo = glm::min(clo, items[i].lo + items[i].hi);
      chi = glm::max(chi, items[i].lo + items[i].hi);
    }
    nodes_.push_back(node);
    if (leaf(node)) continue;
    const int axis = chi.x - clo.x >= chi.y - clo.y ? 0 : 1;
    const uint32_t mid = t.begin + (t.end - t.begin) / 2;
    std::nth_element(items.begin() + t.begin, items.begin() + mid, items.begin() + t.end,
                     [axis](const Item& p, const Item& q) { return (p.lo + p.hi)[axis] < (q.lo + q.hi)[axis]; });
    tasks.push_back({mid, t.end, idx, true});
    tasks.push_back({t.begin, mid, 0, false});
  }
  // Stored in tree order, the hash table pointing there; permuted in place, cycle by cycle.
  std::vector<uint32_t> where(n);  // where each segment goes
  for (uint32_t i = 0; i < n; ++i) where[items[i].k] = i;
  items = {};
  for (uint32_t& v : slots_)
    if (v != 0) v = where[v - 1] + 1;
  for (uint32_t k = 0; k < n; ++k)
    while (where[k] != k) {  // send the segment at k where it goes, and take that one's place
      const uint32_t to = where[k];
      std::swap(unique[k], unique[to]);
      std::swap(count_[k], count_[to]);
      std::swap(where[k], where[to]);
    }
  segs_ = std::move(unique);
}

bool SegmentIndex::contains(const Seg& s) const { return slots_[slot(s, segs_)] != 0; }

SegmentIndex::Hit SegmentIndex::nearest(glm::dvec2 p, double enough,
                                        std::initializer_list<uint32_t> hints) const {
  Hit best{INFINITY, 0};
  if (nodes_.empty()) return best;
  const auto n = uint32_t(segs_.size());
  for (uint32_t h : hints)  // and the segments stored beside it, most often its leaf
    for (uint32_t k = h > kHintReach ? h - kHintReach : 0; k <= h + kHintReach && k < n; ++k) {
      const double d = distance(p, segs_[k]);
      if (d < best.dist) best = {d, k, false};
      if (d <= enough) return best;
    }
  auto box2 = [&](uint32_t k) {  // squared distance from p to node k's box
    const Node& n = nodes_[k];
    const double dx = std::max({n.lo.x - p.x, 0.0, p.x - n.hi.x});
    const double dy = std::max({n.lo.y - p.y, 0.0, p.y - n.hi.y});
    return dx * dx + dy * dy;
  };
  struct Item {
    uint32_t node;
    double dist2;
  };
  Item stack[kMaxTreeDepth];
  int top = 0;
  Item cur{0, box2(0)};
  double best2 = best.dist * best.dist;
  for (;;) {
    ++tests_;
    if (cur.dist2 < best2) {
      const Node& n = nodes_[cur.node];
      if (!leaf(n)) {  // the nearer child now, the other later
        Item a{cur.node + 1, box2(cur.node + 1)}, b{n.right, box2(n.right)};
        if (b.dist2 < a.dist2) std::swap(a, b);
        stack[top++] = b;
        cur = a;
        continue;
      }
      tests_ += n.end - n.begin;
      for (uint32_t i = n.begin; i < n.end; ++i) {
        const double d = distance(p, segs_[i]);
        if (d < best.dist) {
          best = {d, i, false};
          best2 = d * d;
          if (d <= enough) return best;
        }
      }
    }
    if (top == 0) {
      best.exact = true;
      return best;
    }
    cur = stack[--top];
  }
}

SegmentIndex::Coverage SegmentIndex::cover(const Seg& s, double r) const {
  Coverage c;
  if (nodes_.empty()) return c;
  const glm::dvec2 v = s.b - s.a;
  auto near = [&](const Node& n) {  // s meets n's box grown by r
    double t0 = 0.0, t1 = 1.0;
    for (int k = 0; k < 2; ++k) {
      const double lo = n.lo[k] - r, hi = n.hi[k] + r;
      if (v[k] == 0.0) {
        if (s.a[k] < lo || s.a[k] > hi) return false;
        continue;
      }
      const double ta = (lo - s.a[k]) / v[k], tb = (hi - s.a[k]) / v[k];
      t0 = std::max(t0, std::min(ta, tb));
      t1 = std::min(t1, std::max(ta, tb));
    }
    return t0 <= t1;
  };
  std::vector<glm::dvec2> parts;
  uint32_t stack[kMaxTreeDepth + 1];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    ++tests_;
    if (!near(n)) continue;
    if (!leaf(n)) {
      const uint32_t first = uint32_t(&n - nodes_.data()) + 1;
      stack[top++] = n.right;
      stack[top++] = first;
      continue;
    }
    tests_ += n.end - n.begin;
    for (uint32_t i = n.begin; i < n.end; ++i) {
      const glm::dvec2 iv = within_interval(s, segs_[i], r);
      if (iv.x <= 0.0 && iv.y >= 1.0) return {1.0, int64_t(i)};
      const double lo = std::max(iv.x, 0.0), hi = std::min(iv.y, 1.0);
      if (lo < hi) parts.emplace_back(lo, hi);
    }
  }
  std::sort(parts.begin(), parts.end(), [](glm::dvec2 p, glm::dvec2 q) { return p.x < q.x; });
  double end = 0.0, gaps = 0.0;  // the gaps between the parts, left to right: none gives 1 exactly
  for (glm::dvec2 p : parts) {
    gaps += std::max(0.0, p.x - end);
    end = std::max(end, p.y);
  }
  gaps += 1.0 - end;
  c.share = std::clamp(1.0 - gaps, 0.0, 1.0);
  return c;
}

}  // namespace inkline::diff_detail
