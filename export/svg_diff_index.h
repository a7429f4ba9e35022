#pragma once
// inkline diff's segment index (private to export/svg_diff*): one drawing's segments,
// deduplicated and sorted, in a bounding-volume hierarchy for the two questions the diff asks
// of the other drawing: the nearest segment to a point, and which parts of a segment lie
// within a distance of any. Works in the caller's (scaled) coordinates: |x|, |y| < 1, so that
// no difference or square overflows.
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::diff_detail {

/// A segment with a ≤ b in (x, y) order, so that a segment and its reverse are equal; a == b
/// is a point. Equal means the same doubles (0 and -0 alike).
struct Seg {
  glm::dvec2 a, b;
  friend bool operator==(const Seg&, const Seg&) = default;
};

/// The segment p–q with its ends ordered.
Seg make_seg(glm::dvec2 p, glm::dvec2 q);

/// Distance from p to s.
double distance(glm::dvec2 p, const Seg& s);

/// The parameter interval [lo, hi] of s (s.a at 0, s.b at 1) whose points are within r of
/// target, not clipped to [0, 1]; lo > hi when there is none. Exact up to rounding: the line
/// through s meets the capsule around target in one interval, the hull of its meetings with
/// the two end disks and the middle rectangle.
glm::dvec2 within_interval(const Seg& s, const Seg& target, double r);

class SegmentIndex {
 public:
  /// Indexes the segments (duplicates and reversed duplicates merged, counted in count()).
  explicit SegmentIndex(std::vector<Seg> segs);

  size_t size() const { return segs_.size(); }
  /// Segment k, in the tree's order: neighbours in k are near each other.
  const Seg& seg(uint32_t k) const { return segs_[k]; }
  /// How many times segment k was given.
  uint32_t count(uint32_t k) const { return count_[k]; }
  /// Whether exactly this segment is indexed.
  bool contains(const Seg& s) const;

  struct Hit {
    double dist;         // distance to segment seg (inf when the index is empty)
    uint32_t seg;
    bool exact = false;  // seg is the nearest (else dist is only at least the nearest distance)
  };
  /// The nearest segment to p; the search stops at the first one within `enough` (then dist is
  /// an upper bound of the nearest distance, at most enough; otherwise it is the nearest).
  /// The segments `hints` (likely near, e.g. nearest to a neighbouring point) and those stored
  /// beside them are tried first.
  Hit nearest(glm::dvec2 p, double enough, std::initializer_list<uint32_t> hints = {}) const;

  struct Coverage {
    double share = 0.0;  // share of s's parameter range within r of some segment, in [0, 1]
    int64_t whole = -1;  // a segment within r of all of s, or -1 (the search stops at one)
  };
  /// Which share of s lies within r of the indexed segments (the union of within_interval).
  Coverage cover(const Seg& s, double r) const;

  /// Segments and nodes visited so far in the tree by nearest() and cover(): the queries' work
  /// beyond their hints (which are a few per measured point).
  uint64_t tests() const { return tests_; }

 private:
  struct Node {
    glm::dvec2 lo, hi;        // bounding box of the segments below
    uint32_t begin, end;      // their range in segs_
    uint32_t right = 0;       // second child (the first is the next node); leaf when end - begin ≤ kLeaf
  };
  static constexpr uint32_t kLeaf = 4;  // segments per leaf at most

  bool leaf(const Node& n) const { return n.end - n.begin <= kLeaf; }

  // Slot of s in the hash table slots_: where it is, or the empty slot where it would go.
  size_t slot(const Seg& s, const std::vector<Seg>& segs) const;

  std::vector<Seg> segs_;         // unique, in tree order (leaves' segments side by side)
  std::vector<uint32_t> count_;   // multiplicity of each
  std::vector<uint32_t> slots_;   // open addressing over the exact segments: index + 1, 0 empty
  std::vector<Node> nodes_;       // depth-first, root first
  mutable uint64_t tests_ = 0;
};

}  // namespace inkline::diff_detail
