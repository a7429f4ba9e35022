#include "link/path_stats.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace inkline {
double path_length(const Path& p) {
  double len = 0.0;
  for (size_t i = 1; i < p.points.size(); ++i) len += glm::length(p.points[i] - p.points[i - 1]);
  if (p.closed && p.points.size() > 2) len += glm::length(p.points.front() - p.points.back());
  return len;
}

size_t count_zigzags(const Path& p, const ZigzagOptions& opt) {
  // The path's pieces, in order, zero-length ones left out.
  std::vector<glm::dvec2> dir;
  std::vector<double> len;
  const size_t n = p.points.size();
  const size_t pieces = p.closed && n > 2 ? n : (n > 0 ? n - 1 : 0);
  for (size_t i = 0; i < pieces; ++i) {
    const glm::dvec2 d = p.points[(i + 1) % n] - p.points[i];
    const double l = glm::length(d);
    if (l == 0.0) continue;
    dir.push_back(d / l);
    len.push_back(l);
  }
  const size_t m = dir.size();
  if (m < 2) return 0;
  const double max_rad = radians(opt.angle_deg);
  const bool wrap = p.closed && n > 2;

  // Vertex k sits between piece k - 1 (arriving) and piece k (leaving).
  std::vector<uint8_t> reversal(m, 0);
  for (size_t k = wrap ? 0 : 1; k < m; ++k) {
    const glm::dvec2 in = dir[(k + m - 1) % m];
    double run = 0.0;  // path length from the vertex to the start of piece j
    for (size_t step = 0; step < m - 1 && run <= opt.window_px; ++step) {
      const size_t j = (k + step) % m;
      if (!wrap && k + step >= m) break;
      const glm::dvec2 out = dir[j];
      if (std::atan2(std::fabs(in.x * out.y - in.y * out.x), glm::dot(in, out)) > max_rad) {
        reversal[k] = 1;
        break;
      }
      run += len[j];
    }
  }
  // Count runs of reversal vertices, merging those within the window of each other.
  size_t count = 0;
  double since = opt.window_px + 1.0;  // path length since the last reversal vertex
  for (size_t k = 0; k < m; ++k) {
    if (reversal[k]) {
      if (since > opt.window_px) ++count;
      since = 0.0;
    }
    since += len[k];
  }
  if (wrap && count > 1 && reversal[0]) {
    // The last run may continue into the first across the start.
    double tail = 0.0;
    size_t k = m;
    while (k > 0 && !reversal[k - 1]) tail += len[--k];
    if (k > 0) tail += len[k - 1];  // from the last reversal vertex on
    if (k > 0 && tail <= opt.window_px) --count;
  }
  return count;
}

PathStats path_stats(const std::vector<Path>& paths, const ZigzagOptions& opt) {
  PathStats st;
  st.paths = paths.size();
  std::vector<double> lengths;
  lengths.reserve(paths.size());
  for (const Path& p : paths) {
    st.closed_paths += p.closed ? 1 : 0;
    st.zigzags += count_zigzags(p, opt);
    lengths.push_back(path_length(p));
  }
  if (!lengths.empty()) {
    st.max_length_px = *std::max_element(lengths.begin(), lengths.end());
    st.median_length_px = median(std::move(lengths));
  }
  return st;
}

}  // namespace inkline
