#pragma once
// A uniform grid of image-space segments, for finding those near a point: the particles
// near a path, the pieces of last frame's paths near a particle. Cells of a given size
// over the segments' bounding box (made larger when the box is so big that the grid would
// hold far more cells than segments; points outside fall in its border cells), the
// segments of each cell in one array (compressed rows), in the order they were added.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

class SegmentGrid {
 public:
  /// Segment i (a[i] -> b[i]) in every cell it passes (sampled at least once a cell).
  SegmentGrid(const std::vector<glm::dvec2>& a, const std::vector<glm::dvec2>& b, double cell) {
    lo_ = glm::dvec2(0.0);
    glm::dvec2 hi(0.0);
    for (size_t i = 0; i < a.size(); ++i) {
      if (i == 0) lo_ = hi = a[0];
      lo_ = glm::min(lo_, glm::min(a[i], b[i]));
      hi = glm::max(hi, glm::max(a[i], b[i]));
    }
    const glm::dvec2 size = hi - lo_;
    const double most_cells = 4.0 * double(a.size()) + 1024.0;
    cell_ = std::max(cell, std::sqrt(size.x * size.y / most_cells));
    nx_ = int(std::min(most_cells, std::floor(size.x / cell_))) + 1;
    ny_ = int(std::min(most_cells, std::floor(size.y / cell_))) + 1;
    // Each segment's cells (without repeats), then a counting sort by cell: within a cell,
    // the segments in the order they were added.
    std::vector<uint32_t> cells, first(a.size() + 1, 0);
    for (uint32_t i = 0; i < a.size(); ++i) {
      const size_t from = cells.size();
      const double steps = std::min(most_cells, std::ceil(glm::length(b[i] - a[i]) / cell_));
      const int n = 1 + int(steps);
      for (int k = 0; k <= n; ++k) cells.push_back(index(a[i] + (b[i] - a[i]) * (double(k) / n)));
      std::sort(cells.begin() + ptrdiff_t(from), cells.end());
      cells.erase(std::unique(cells.begin() + ptrdiff_t(from), cells.end()), cells.end());
      first[i + 1] = uint32_t(cells.size());
    }
    start_.assign(size_t(nx_) * size_t(ny_) + 1, 0);
    for (uint32_t c : cells) ++start_[c + 1];
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(cells.size());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t i = 0; i < a.size(); ++i)
      for (uint32_t k = first[i]; k < first[i + 1]; ++k) items_[fill[cells[k]]++] = i;
  }

  /// Calls f(segment) for every segment in the 3 × 3 cells around p (a segment may come
  /// more than once, from several cells): all those within one cell of p, and some farther.
  template <class F>
  void near(glm::dvec2 p, F f) const {
    const int cx = column(p.x), cy = row(p.y);
    for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
      for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) {
        const size_t c = size_t(y) * size_t(nx_) + size_t(x);
        for (uint32_t k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
      }
  }
  double cell() const { return cell_; }

 private:
  int column(double x) const { return int(std::clamp(std::floor((x - lo_.x) / cell_), 0.0, double(nx_ - 1))); }
  int row(double y) const { return int(std::clamp(std::floor((y - lo_.y) / cell_), 0.0, double(ny_ - 1))); }
  uint32_t index(glm::dvec2 p) const { return uint32_t(row(p.y) * nx_ + column(p.x)); }

  glm::dvec2 lo_{0.0};
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<uint32_t> start_;  // per cell, where its segments begin in items_
  std::vector<uint32_t> items_;
};

}  // namespace inkline
