#include "raster/shaded_mesh.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/errors.h"
#include "core/math.h"
#include "raster/gl.h"
#include "raster/gl_context.h"

namespace inkline {

std::vector<glm::vec3> corner_normals(const MeshGeometry& g, double smooth_angle_deg) {
  const size_t nf = g.n_faces();
  // Faces around each vertex (CSR).
  std::vector<uint32_t> start(g.positions.size() + 1, 0), around(nf * 3);
  for (const auto& f : g.faces)
    for (int k = 0; k < 3; ++k) ++start[f[k] + 1];
  for (size_t v = 0; v < g.positions.size(); ++v) start[v + 1] += start[v];
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (uint32_t fi = 0; fi < nf; ++fi)
    for (int k = 0; k < 3; ++k) around[fill[g.faces[fi][k]]++] = fi;

  std::vector<double> area(nf);
  for (size_t fi = 0; fi < nf; ++fi) {
    const auto& f = g.faces[fi];
    area[fi] = 0.5 * glm::length(glm::cross(g.positions[f[1]] - g.positions[f[0]],
                                            g.positions[f[2]] - g.positions[f[0]]));
  }
  const double min_cos = std::cos(radians(smooth_angle_deg));
  std::vector<glm::vec3> out(nf * 3);
  for (size_t fi = 0; fi < nf; ++fi) {
    const glm::dvec3 nf_ = g.face_normals[fi];
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = g.faces[fi][k];
      glm::dvec3 sum(0.0);
      for (uint32_t j = start[v]; j < start[v + 1]; ++j) {
        const uint32_t o = around[j];
        if (glm::dot(g.face_normals[o], nf_) >= min_cos) sum += area[o] * g.face_normals[o];
      }
      const double len = glm::length(sum);
      out[fi * 3 + k] = glm::vec3(len > 0.0 ? sum / len : nf_);
    }
  }
  return out;
}

std::vector<float> ShadedMesh::vertex_data(const MeshGeometry& g, double smooth_angle_deg) const {
  const std::vector<glm::vec3> normals = corner_normals(g, smooth_angle_deg);
  std::vector<float> data;
  data.reserve(g.n_faces() * 18);
  for (size_t fi = 0; fi < g.n_faces(); ++fi)
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p = g.positions[g.faces[fi][k]] - origin_;
      const glm::vec3 n = normals[fi * 3 + k];
      data.insert(data.end(), {float(p.x), float(p.y), float(p.z), n.x, n.y, n.z});
    }
  return data;
}

ShadedMesh::ShadedMesh(const MeshGeometry& g, double smooth_angle_deg) {
  shared_gl_context().make_current();
  origin_ = (g.bbox_min + g.bbox_max) * 0.5;
  radius_ = 0.5 * glm::length(g.bbox_max - g.bbox_min);
  const std::vector<float> data = vertex_data(g, smooth_angle_deg);
  n_vertices_ = GLsizei(g.n_faces() * 3);
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  gl::check("uploading the shaded mesh");
}

void ShadedMesh::move_to(const MeshGeometry& g, double smooth_angle_deg) {
  shared_gl_context().make_current();
  if (GLsizei(g.n_faces() * 3) != n_vertices_) throw InternalError("inkline: the shaded mesh was moved to other geometry");
  const glm::dvec3 centre = (g.bbox_min + g.bbox_max) * 0.5;
  radius_ = 0.5 * glm::length(g.bbox_max - g.bbox_min) + glm::length(centre - origin_);
  const std::vector<float> data = vertex_data(g, smooth_angle_deg);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(data.size() * sizeof(float)), data.data());
  gl::check("moving the shaded mesh");
}

ShadedMesh::~ShadedMesh() {
  try {
    shared_gl_context().make_current();
  } catch (...) {
    return;  // no context left to free the buffer in: leave it
  }
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void ShadedMesh::draw() const {
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, n_vertices_);
  glBindVertexArray(0);
}

}  // namespace inkline
