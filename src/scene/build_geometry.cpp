#include "scene/build_geometry.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

namespace inkline {
namespace {

glm::dvec3 to_glm(const Mesh::Point& p) { return {p[0], p[1], p[2]}; }

// The face's corners in the winding order that keeps the outward normal after to_world.
glm::uvec3 corners(const Mesh& mesh, Mesh::FaceHandle fh, uint32_t base, bool flip) {
  glm::uvec3 c;
  int k = 0;
  for (auto vh : mesh.fv_range(fh)) c[k++] = base + uint32_t(vh.idx());
  if (flip) std::swap(c[1], c[2]);
  return c;
}

}  // namespace

glm::dmat4 fit_transform(const Mesh& mesh) {
  if (mesh.n_vertices() == 0) return glm::dmat4(1.0);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (auto vh : mesh.vertices()) {
    lo = glm::min(lo, to_glm(mesh.point(vh)));
    hi = glm::max(hi, to_glm(mesh.point(vh)));
  }
  const glm::dvec3 size = hi - lo;
  const double largest = std::max({size.x, size.y, size.z});
  const double s = largest > 0.0 ? 1.0 / largest : 1.0;
  return glm::scale(glm::dmat4(1.0), glm::dvec3(s)) *
         glm::translate(glm::dmat4(1.0), -(lo + hi) * 0.5);
}

void append_geometry(MeshGeometry& g, const Mesh& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index) {
  const uint32_t vbase = uint32_t(g.positions.size());
  const size_t first_edge = g.edges.size();
  const bool flip = glm::determinant(glm::dmat3(to_world)) < 0.0;
  OpenMesh::FPropHandleT<bool> degenerate_prop;
  const bool has_degenerate = mesh.get_property_handle(degenerate_prop, "inkline:degenerate");
  auto is_degenerate = [&](Mesh::FaceHandle fh) {
    return has_degenerate && mesh.property(degenerate_prop, fh);
  };
  auto is_non_manifold = [&](Mesh::FaceHandle fh) {
    return mesh.has_face_status() && mesh.status(fh).fixed_nonmanifold();
  };

  // Vertices, transformed; the bounding box grows with them.
  const bool first = g.positions.empty();
  for (auto vh : mesh.vertices()) {
    const glm::dvec3 p = glm::dvec3(to_world * glm::dvec4(to_glm(mesh.point(vh)), 1.0));
    if (first && vh.idx() == 0) g.bbox_min = g.bbox_max = p;
    g.bbox_min = glm::min(g.bbox_min, p);
    g.bbox_max = glm::max(g.bbox_max, p);
    g.positions.push_back(p);
  }

  // Faces: degenerate ones left out; the others keep their normals.
  std::vector<uint32_t> face_index(mesh.n_faces(), MeshEdge::kNoFace);
  for (auto fh : mesh.faces()) {
    if (is_degenerate(fh)) continue;
    const glm::uvec3 c = corners(mesh, fh, vbase, flip);
    const glm::dvec3 n = glm::cross(g.positions[c[1]] - g.positions[c[0]],
                                    g.positions[c[2]] - g.positions[c[0]]);
    const double len = glm::length(n);
    if (!(len > 0.0)) continue;  // collapsed by the transform (e.g. a zero scale)
    face_index[fh.idx()] = uint32_t(g.faces.size());
    g.faces.push_back(c);
    g.face_normals.push_back(n / len);
    g.face_mesh.push_back(mesh_index);
  }

  // Edges between faces that line detection may use.
  for (auto eh : mesh.edges()) {
    const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
    const auto fa = mesh.face_handle(h0), fb = mesh.face_handle(h1);
    bool usable = true;
    for (auto fh : {fa, fb}) {
      if (!fh.is_valid()) continue;
      if (is_non_manifold(fh) || face_index[fh.idx()] == MeshEdge::kNoFace) usable = false;
    }
    if (!usable || (!fa.is_valid() && !fb.is_valid())) continue;
    // f0 is the face whose (world-space) boundary runs v0 -> v1.
    const auto h = fa.is_valid() ? h0 : h1;
    MeshEdge e;
    e.v0 = vbase + uint32_t(mesh.from_vertex_handle(h).idx());
    e.v1 = vbase + uint32_t(mesh.to_vertex_handle(h).idx());
    if (flip) std::swap(e.v0, e.v1);  // the corners were swapped too
    const auto f_other = mesh.opposite_face_handle(h);
    e.f0 = face_index[mesh.face_handle(h).idx()];
    e.f1 = f_other.is_valid() ? face_index[f_other.idx()] : MeshEdge::kNoFace;
    e.normal_cos = e.f1 == MeshEdge::kNoFace
                       ? 1.0
                       : glm::dot(g.face_normals[e.f0], g.face_normals[e.f1]);
    g.edges.push_back(e);
    g.edge_mesh.push_back(mesh_index);
  }
  extend_edge_index(g, vbase, first_edge);  // the edges around each vertex, by sharpness
}

}  // namespace inkline
