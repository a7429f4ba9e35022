#include "link/assemble_paths.h"

namespace inkline {
namespace {

void add_point(Path& p, glm::dvec2 x, double z) {
  if (!p.points.empty() && p.points.back() == x) return;
  p.points.push_back(x);
  p.depth.push_back(z);
}

void add_via(Path& p, const std::vector<LinkVia>& via, size_t end) {
  if (end < via.size() && via[end].has_via) add_point(p, via[end].point, via[end].depth);
}

}  // namespace

std::vector<Path> assemble_paths(const std::vector<Segment>& segs,
                                 const std::vector<SegmentEnd>& links,
                                 const std::vector<uint32_t>& edge_mesh,
                                 const std::vector<LinkVia>& via) {
  const size_t n = segs.size();
  std::vector<uint8_t> visited(n, 0);
  std::vector<Path> paths;

  // Walks from segment `start`, entered through end `enter`, until the chain ends or comes
  // back to a visited segment (then, if it is `start`, the path is closed).
  auto walk = [&](int32_t start, int enter) {
    Path path;
    const uint32_t first_edge = segs[size_t(start)].edge;
    path.mesh = first_edge < edge_mesh.size() ? edge_mesh[first_edge] : 0;
    int32_t cur = start;
    int e = enter;
    while (true) {
      visited[size_t(cur)] = 1;
      const Segment& s = segs[size_t(cur)];
      path.kind = path.kind | s.kind;
      if (e == 0) add_point(path, s.a, s.za), add_point(path, s.b, s.zb);
      else add_point(path, s.b, s.zb), add_point(path, s.a, s.za);
      const size_t out_end = 2 * size_t(cur) + size_t(1 - e);
      const SegmentEnd next = links[out_end];
      if (next.seg < 0) break;
      add_via(path, via, out_end);
      const size_t in_end = 2 * size_t(next.seg) + next.end;
      if (visited[size_t(next.seg)]) {
        path.closed = next.seg == start;
        if (path.closed) add_via(path, via, in_end);
        break;
      }
      add_via(path, via, in_end);
      cur = next.seg;
      e = next.end;
    }
    if (path.closed && path.points.size() > 1 && path.points.back() == path.points.front()) {
      path.points.pop_back();
      path.depth.pop_back();
    }
    paths.push_back(std::move(path));
  };

  for (size_t i = 0; i < n; ++i) {
    if (visited[i]) continue;
    if (links[2 * i].seg < 0) walk(int32_t(i), 0);
    else if (links[2 * i + 1].seg < 0) walk(int32_t(i), 1);
  }
  for (size_t i = 0; i < n; ++i)
    if (!visited[i]) walk(int32_t(i), 0);  // what is left lies on cycles
  return paths;
}

}  // namespace inkline
