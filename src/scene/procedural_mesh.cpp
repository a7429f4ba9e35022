#include "scene/procedural_mesh.h"

#include "core/math.h"
#include "scene/wave_surface.h"

#include <cmath>
#include <vector>

namespace inkline {
namespace {

using P = Mesh::Point;
using VH = Mesh::VertexHandle;

void add_quad(Mesh& m, VH a, VH b, VH c, VH d) {  // counter-clockwise seen from outside
  m.add_face(a, b, c);
  m.add_face(a, c, d);
}

// A grid of cells × cells quads on the (cells + 1)² points, row by row (point i + j·(cells + 1)
// is column i of row j): two triangles a quad, quad (i, j) giving faces 2·(i + j·cells) and
// the next, counter-clockwise seen from +z when the rows run along +y.
Mesh grid_mesh(const std::vector<glm::dvec3>& points, int cells) {
  Mesh m;
  std::vector<VH> v;
  v.reserve(points.size());
  for (const glm::dvec3& p : points) v.push_back(m.add_vertex(P(p.x, p.y, p.z)));
  auto at = [&](int i, int j) { return v[size_t(j * (cells + 1) + i)]; };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) add_quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return m;
}

}  // namespace

Mesh make_cube(double side) {
  Mesh m;
  const double h = side / 2.0;
  VH v[8];
  for (int i = 0; i < 8; ++i)
    v[i] = m.add_vertex(P(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h));
  add_quad(m, v[0], v[2], v[3], v[1]);  // z = -h
  add_quad(m, v[4], v[5], v[7], v[6]);  // z = +h
  add_quad(m, v[0], v[1], v[5], v[4]);  // y = -h
  add_quad(m, v[2], v[6], v[7], v[3]);  // y = +h
  add_quad(m, v[0], v[4], v[6], v[2]);  // x = -h
  add_quad(m, v[1], v[3], v[7], v[5]);  // x = +h
  return m;
}

Mesh make_uv_sphere(double radius, int segments, int rings) {
  Mesh m;
  const VH south = m.add_vertex(P(0, 0, -radius));
  std::vector<VH> grid;  // rings - 1 latitude circles of `segments` vertices
  for (int j = 1; j < rings; ++j) {
    const double theta = kPi * j / rings - kPi / 2;  // latitude
    for (int i = 0; i < segments; ++i) {
      const double phi = 2 * kPi * i / segments;
      grid.push_back(m.add_vertex(P(radius * std::cos(theta) * std::cos(phi),
                                    radius * std::cos(theta) * std::sin(phi),
                                    radius * std::sin(theta))));
    }
  }
  const VH north = m.add_vertex(P(0, 0, radius));
  auto at = [&](int j, int i) { return grid[size_t(j * segments + (i % segments))]; };
  for (int i = 0; i < segments; ++i) {
    m.add_face(south, at(0, i + 1), at(0, i));
    m.add_face(north, at(rings - 2, i), at(rings - 2, i + 1));
    for (int j = 0; j + 1 < rings - 1; ++j)
      add_quad(m, at(j, i), at(j, i + 1), at(j + 1, i + 1), at(j + 1, i));
  }
  return m;
}

Mesh make_torus(double R, double r, int segments, int tube_segments) {
  Mesh m;
  std::vector<VH> v;
  for (int i = 0; i < segments; ++i) {
    const double u = 2 * kPi * i / segments;
    for (int j = 0; j < tube_segments; ++j) {
      const double w = 2 * kPi * j / tube_segments;
      v.push_back(m.add_vertex(P((R + r * std::cos(w)) * std::cos(u),
                                 (R + r * std::cos(w)) * std::sin(u), r * std::sin(w))));
    }
  }
  auto at = [&](int i, int j) {
    return v[size_t((i % segments) * tube_segments + (j % tube_segments))];
  };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < tube_segments; ++j)
      add_quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return m;
}

Mesh make_plane(double side, int cells) {
  std::vector<glm::dvec3> p;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i)
      p.push_back({side * (double(i) / cells - 0.5), side * (double(j) / cells - 0.5), 0.0});
  return grid_mesh(p, cells);
}

Mesh make_wave(const WaveOptions& o, double t_s) { return grid_mesh(wave_positions(o, t_s), o.cells); }

void append_mesh(Mesh& dst, const Mesh& src, double scale, const OpenMesh::Vec3d& offset) {
  std::vector<VH> map;
  map.reserve(src.n_vertices());
  for (auto vh : src.vertices()) map.push_back(dst.add_vertex(src.point(vh) * scale + offset));
  for (auto fh : src.faces()) {
    std::vector<VH> f;
    for (auto vh : src.fv_range(fh)) f.push_back(map[size_t(vh.idx())]);
    dst.add_face(f);
  }
}

}  // namespace inkline
