#pragma once
// A MeshGeometry uploaded once for the shading passes (tone, direction, shadow map), which
// all draw from it: one vertex per face corner, with crease-aware smooth normals.
#include <cstddef>

#include <glm/glm.hpp>

#include "core/mesh_geometry.h"

namespace inkline {

/// Per-corner normals: the area-weighted mean of the normals of the faces around the corner's
/// vertex that differ from the corner's own face normal by at most smooth_angle_deg (so
/// creases stay sharp). Unit length; a face's own normal where the mean vanishes.
std::vector<glm::vec3> corner_normals(const MeshGeometry& g, double smooth_angle_deg);

/// A vertex array in the process-wide context with attribute 0 = position (relative to
/// `origin`), 1 = corner normal.
class ShadedMesh {
 public:
  ShadedMesh(const MeshGeometry& g, double smooth_angle_deg);
  ~ShadedMesh();
  ShadedMesh(const ShadedMesh&) = delete;
  ShadedMesh& operator=(const ShadedMesh&) = delete;

  void draw() const;  // all its triangles, with the bound program
  /// Uploads g's positions and normals over the old ones (the same faces, moved); the radius
  /// grows to enclose them from the origin, which stays.
  void move_to(const MeshGeometry& g, double smooth_angle_deg);
  glm::dvec3 origin() const { return origin_; }  // bounding-box centre [world]
  double radius() const { return radius_; }      // half the bounding-box diagonal [world units]

 private:
  std::vector<float> vertex_data(const MeshGeometry& g, double smooth_angle_deg) const;

  unsigned vao_ = 0, buffer_ = 0;  // GLuint
  int n_vertices_ = 0;
  glm::dvec3 origin_{0.0};
  double radius_ = 0.0;
};

}  // namespace inkline
