#include "animate/pose_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/tolerances.h"

namespace inkline::animate {
namespace {

constexpr uint32_t kNoMesh = std::numeric_limits<uint32_t>::max();

uint32_t mesh_of_face(const MeshGeometry& g, size_t f) { return f < g.face_mesh.size() ? g.face_mesh[f] : 0; }

// The largest factor by which the linear part of m stretches a length.
double stretch(const glm::dmat4& m) {
  return std::max({glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])), glm::length(glm::dvec3(m[2]))});
}

// Whether the linear part of m is a rotation times a uniform scale (angles are kept).
bool keeps_angles(const glm::dmat4& m) {
  const glm::dvec3 a(m[0]), b(m[1]), c(m[2]);
  const double s = glm::dot(a, a), eps = tol::kSimilarityRel * s;
  return std::abs(glm::dot(b, b) - s) <= eps && std::abs(glm::dot(c, c) - s) <= eps &&
         std::abs(glm::dot(a, b)) <= eps && std::abs(glm::dot(a, c)) <= eps && std::abs(glm::dot(b, c)) <= eps;
}

}  // namespace

std::vector<Sphere> mesh_spheres(const MeshGeometry& g, size_t mesh_count) {
  std::vector<glm::dvec3> lo(mesh_count, glm::dvec3(INFINITY)), hi(mesh_count, glm::dvec3(-INFINITY));
  for (size_t f = 0; f < g.faces.size(); ++f) {
    const uint32_t m = mesh_of_face(g, f);
    if (m >= mesh_count) continue;
    for (int k = 0; k < 3; ++k) {
      lo[m] = glm::min(lo[m], g.positions[g.faces[f][k]]);
      hi[m] = glm::max(hi[m], g.positions[g.faces[f][k]]);
    }
  }
  std::vector<Sphere> out(mesh_count);
  for (size_t m = 0; m < mesh_count; ++m)
    if (lo[m].x <= hi[m].x) out[m] = {(lo[m] + hi[m]) * 0.5, 0.5 * glm::length(hi[m] - lo[m])};
  return out;
}

Sphere enclosing(const std::vector<Sphere>& spheres) {
  if (spheres.empty()) return {};
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const Sphere& s : spheres) lo = glm::min(lo, s.centre - s.radius), hi = glm::max(hi, s.centre + s.radius);
  Sphere out{(lo + hi) * 0.5, 0.0};
  for (const Sphere& s : spheres) out.radius = std::max(out.radius, glm::length(s.centre - out.centre) + s.radius);
  return out;
}

Sphere moved_bounds(const std::vector<Sphere>& spheres, const std::vector<glm::dmat4>& motion) {
  std::vector<Sphere> moved;
  for (size_t m = 0; m < spheres.size(); ++m) {
    if (spheres[m].radius == 0.0 && spheres[m].centre == glm::dvec3(0.0)) continue;  // no faces
    const glm::dmat4& M = m < motion.size() ? motion[m] : glm::dmat4(1.0);
    moved.push_back({glm::dvec3(M * glm::dvec4(spheres[m].centre, 1.0)), spheres[m].radius * stretch(M)});
  }
  if (moved.size() == 1) return moved[0];
  return enclosing(moved);
}

MeshGeometry pose_geometry(const MeshGeometry& rest, const std::vector<glm::dmat4>& motion) {
  MeshGeometry g = rest;
  auto motion_of = [&](uint32_t m) -> const glm::dmat4* {
    return m < motion.size() && motion[m] != glm::dmat4(1.0) ? &motion[m] : nullptr;
  };
  // Which mesh each vertex belongs to (by its faces).
  std::vector<uint32_t> vertex_mesh(g.positions.size(), kNoMesh);
  for (size_t f = 0; f < g.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) vertex_mesh[g.faces[f][k]] = mesh_of_face(g, f);
  for (size_t v = 0; v < g.positions.size(); ++v)
    if (const glm::dmat4* M = vertex_mesh[v] == kNoMesh ? nullptr : motion_of(vertex_mesh[v]))
      g.positions[v] = glm::dvec3(*M * glm::dvec4(g.positions[v], 1.0));
  for (size_t f = 0; f < g.faces.size(); ++f)
    if (const glm::dmat4* M = motion_of(mesh_of_face(g, f))) {
      const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(*M)));
      g.face_normals[f] = glm::normalize(normal_matrix * g.face_normals[f]);
    }
  bool angles_changed = false;
  for (size_t e = 0; e < g.edges.size(); ++e) {
    MeshEdge& edge = g.edges[e];
    if (edge.f1 == MeshEdge::kNoFace) continue;
    const glm::dmat4* M = motion_of(mesh_of_face(g, edge.f0));
    if (M && !keeps_angles(*M)) {
      edge.normal_cos = glm::dot(g.face_normals[edge.f0], g.face_normals[edge.f1]);
      angles_changed = true;
    }
  }
  // The edge index stays (the topology does not change); its sharpness order may not.
  if (angles_changed && has_edge_index(g)) sort_by_sharpness(g);
  g.bbox_min = glm::dvec3(INFINITY);
  g.bbox_max = glm::dvec3(-INFINITY);
  for (const glm::dvec3& p : g.positions) g.bbox_min = glm::min(g.bbox_min, p), g.bbox_max = glm::max(g.bbox_max, p);
  if (g.positions.empty()) g.bbox_min = g.bbox_max = glm::dvec3(0.0);
  return g;
}

}  // namespace inkline::animate
