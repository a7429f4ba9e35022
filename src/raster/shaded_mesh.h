#pragma once
// A MeshGeometry uploaded for shading passes (tone, direction, shadow map): one vertex per
// face corner, with crease-aware smooth normals. Used by tone_image.cpp and
// direction_image.cpp only; GL stays inside src/raster/.
#include <cstddef>

#include <glm/glm.hpp>

#include "core/mesh_geometry.h"
#include "raster/gl.h"

namespace inkline {

/// Per-corner normals: the area-weighted mean of the normals of the faces around the corner's
/// vertex that differ from the corner's own face normal by at most smooth_angle_deg (so
/// creases stay sharp). Unit length; a face's own normal where the mean vanishes.
std::vector<glm::vec3> corner_normals(const MeshGeometry& g, double smooth_angle_deg);

/// Vertex array with attribute 0 = position (relative to `origin`), 1 = corner normal.
struct ShadedMesh {
  GLuint vao = 0, buffer = 0;
  GLsizei n_vertices = 0;
  glm::dvec3 origin{0.0};  // bounding-box centre; positions are uploaded relative to it
  double radius = 0.0;     // half the bounding-box diagonal [world units]

  ShadedMesh(const MeshGeometry& g, double smooth_angle_deg);  // current context
  ~ShadedMesh();
  ShadedMesh(const ShadedMesh&) = delete;
  ShadedMesh& operator=(const ShadedMesh&) = delete;
  void draw() const;
};

/// Reads the bound framebuffer's RGBA8 colour into image-space rows (row 0 at the top).
std::vector<glm::u8vec4> read_rgba_top_down(int width, int height);

}  // namespace inkline
