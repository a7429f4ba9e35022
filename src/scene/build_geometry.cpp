#include "scene/build_geometry.h"

#include <algorithm>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/load_mesh.h"

namespace inkline {
namespace {

// The face's corners in the winding order that keeps the outward normal after to_world.
glm::uvec3 corners(const glm::uvec3& face, uint32_t base, bool flip) {
  glm::uvec3 c = face + glm::uvec3(base);
  if (flip) std::swap(c[1], c[2]);
  return c;
}

/// Room in v for `more` items: at least twice its capacity when it grows, so that appending
/// mesh after mesh stays linear.
template <typename T>
void reserve_more(std::vector<T>& v, size_t more) {
  if (v.capacity() - v.size() < more) v.reserve(std::max(v.size() + more, 2 * v.capacity()));
}

}  // namespace

glm::dmat4 fit_transform(const MeshSoup& mesh) {
  if (mesh.positions.empty()) return glm::dmat4(1.0);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const glm::dvec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 size = hi - lo;
  const double largest = std::max({size.x, size.y, size.z});
  const double s = largest > 0.0 ? 1.0 / largest : 1.0;
  return glm::scale(glm::dmat4(1.0), glm::dvec3(s)) *
         glm::translate(glm::dmat4(1.0), -(lo + hi) * 0.5);
}

glm::dmat4 fit_transform(const Mesh& mesh) {
  MeshSoup points;
  points.positions.reserve(mesh.n_vertices());
  for (auto vh : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(vh);
    points.positions.emplace_back(p[0], p[1], p[2]);
  }
  return fit_transform(points);
}

namespace {

/// append_geometry; with `release` (the mesh itself, handed over), its memory is given back
/// before the edge index is made, which is when loading needs the most.
void append_soup(MeshGeometry& g, const MeshSoup& mesh, const glm::dmat4& to_world,
                 uint32_t mesh_index, MeshSoup* release, bool index_edges = true) {
  const uint32_t vbase = uint32_t(g.positions.size());
  const size_t first_edge = g.edges.size();
  const bool flip = glm::determinant(glm::dmat3(to_world)) < 0.0;

  // Vertices, transformed; the bounding box grows with them.
  const bool first = g.positions.empty();
  reserve_more(g.positions, mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::dvec3 p = glm::dvec3(to_world * glm::dvec4(mesh.positions[v], 1.0));
    if (first && v == 0) g.bbox_min = g.bbox_max = p;
    g.bbox_min = glm::min(g.bbox_min, p);
    g.bbox_max = glm::max(g.bbox_max, p);
    g.positions.push_back(p);
  }

  // Faces: degenerate ones left out; the others keep their normals.
  std::vector<uint32_t> face_index(mesh.n_faces(), MeshEdge::kNoFace);
  size_t kept = 0;
  for (const uint8_t flags : mesh.face_flags) kept += (flags & kFaceDegenerate) ? 0 : 1;
  reserve_more(g.faces, kept);
  reserve_more(g.face_normals, kept);
  reserve_more(g.face_mesh, kept);
  for (size_t f = 0; f < mesh.n_faces(); ++f) {
    if (mesh.face_flags[f] & kFaceDegenerate) continue;
    const glm::uvec3 c = corners(mesh.faces[f], vbase, flip);
    const glm::dvec3 n = glm::cross(g.positions[c[1]] - g.positions[c[0]],
                                    g.positions[c[2]] - g.positions[c[0]]);
    const double len = glm::length(n);
    if (!(len > 0.0)) continue;  // collapsed by the transform (e.g. a zero scale)
    face_index[f] = uint32_t(g.faces.size());
    g.faces.push_back(c);
    g.face_normals.push_back(n / len);
    g.face_mesh.push_back(mesh_index);
  }

  // Edges between faces that line detection may use.
  reserve_more(g.edges, mesh.edges.size());
  reserve_more(g.edge_mesh, mesh.edges.size());
  for (const SoupEdge& se : mesh.edges) {
    const uint32_t fa = se.f0, fb = se.f1;
    bool usable = true;
    for (const uint32_t f : {fa, fb}) {
      if (f == SoupEdge::kNoFace) continue;
      if ((mesh.face_flags[f] & kFaceNonManifold) || face_index[f] == MeshEdge::kNoFace)
        usable = false;
    }
    if (!usable || (fa == SoupEdge::kNoFace && fb == SoupEdge::kNoFace)) continue;
    // f0 is the face whose (world-space) boundary runs v0 -> v1: half-edge 0's face if it
    // has one, else half-edge 1's (which runs v1 -> v0, and has no face opposite).
    const bool h0 = fa != SoupEdge::kNoFace;
    MeshEdge e;
    e.v0 = vbase + (h0 ? se.v0 : se.v1);
    e.v1 = vbase + (h0 ? se.v1 : se.v0);
    if (flip) std::swap(e.v0, e.v1);  // the corners were swapped too
    e.f0 = face_index[h0 ? fa : fb];
    const uint32_t other = h0 ? fb : SoupEdge::kNoFace;
    e.f1 = other != SoupEdge::kNoFace ? face_index[other] : MeshEdge::kNoFace;
    e.normal_cos = e.f1 == MeshEdge::kNoFace
                       ? 1.0
                       : glm::dot(g.face_normals[e.f0], g.face_normals[e.f1]);
    g.edges.push_back(e);
    g.edge_mesh.push_back(mesh_index);
  }
  face_index = {};
  if (release) *release = {};
  if (index_edges) extend_edge_index(g, vbase, first_edge);  // the edges around each vertex, by sharpness
}

}  // namespace

void append_geometry(MeshGeometry& g, const MeshSoup& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index) {
  append_soup(g, mesh, to_world, mesh_index, nullptr);
}

void append_geometry(MeshGeometry& g, MeshSoup&& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index, bool index_edges) {
  append_soup(g, mesh, to_world, mesh_index, &mesh, index_edges);
}

void append_geometry(MeshGeometry& g, const Mesh& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index) {
  append_geometry(g, soup_of(mesh), to_world, mesh_index);  // the rvalue one
}

}  // namespace inkline
