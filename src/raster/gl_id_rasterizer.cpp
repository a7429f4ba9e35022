#include "raster/gl_id_rasterizer.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/errors.h"
#include "core/tolerances.h"
#include "raster/gl.h"
#include "raster/gl_context.h"

namespace inkline {
namespace {

// Positions as uploaded: relative to origin (float precision at large offsets).
std::vector<float> positions_relative_to(const MeshGeometry& g, glm::dvec3 origin) {
  std::vector<float> xyz;
  xyz.reserve(g.positions.size() * 3);
  for (const auto& p : g.positions)
    for (int k = 0; k < 3; ++k) xyz.push_back(float(p[k] - origin[k]));
  return xyz;
}

}  // namespace

struct GlIdRasterizer::Impl {
  std::unique_ptr<gl::Program> program;
  GLuint vao = 0, positions = 0, face_indices = 0, edge_indices = 0;
  GLint mvp_loc = -1, base_loc = -1;
  glm::dvec3 origin{0.0};  // positions are uploaded relative to this point (precision)
  gl::Framebuffer fbo;
  size_t n_faces = 0;
  std::vector<glm::uvec2> edge_vertices;  // v0, v1 of each MeshGeometry edge
  std::vector<uint32_t> lines;            // scratch: the feature lines' vertex indices
  int tile_side = GlIdRasterizer::kTileSidePx;
};

GlIdRasterizer::GlIdRasterizer(const MeshGeometry& g, int tile_side_px) : impl_(std::make_unique<Impl>()) {
  shared_gl_context().make_current();
  Impl& m = *impl_;
  m.tile_side = std::max(1, tile_side_px);
  m.program = std::make_unique<gl::Program>(gl::kIdVertexShader, gl::kIdFragmentShader);
  m.mvp_loc = m.program->uniform("mvp");
  m.base_loc = m.program->uniform("base");
  m.origin = (g.bbox_min + g.bbox_max) * 0.5;
  m.n_faces = g.n_faces();
  m.edge_vertices.reserve(g.edges.size());
  for (const MeshEdge& e : g.edges) m.edge_vertices.emplace_back(e.v0, e.v1);

  const std::vector<float> xyz = positions_relative_to(g, m.origin);
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.positions);
  glBindBuffer(GL_ARRAY_BUFFER, m.positions);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(xyz.size() * sizeof(float)), xyz.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glGenBuffers(1, &m.face_indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.face_indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(g.faces.size() * sizeof(glm::uvec3)),
               g.faces.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &m.edge_indices);
  glBindVertexArray(0);
  gl::check("uploading the mesh");

  // Draw once, faces and a line, so that llvmpipe compiles its shaders and rasterizers now
  // (tens of ms) rather than in the first frame's timing.
  Camera warm_up;
  warm_up.width = warm_up.height = 16;
  warm_up.near_plane = 0.1;
  warm_up.far_plane = 10.0;
  std::vector<FeatureEdge> one_line;
  if (!g.edges.empty()) one_line.push_back({0, EdgeKind::Silhouette});
  render(warm_up, one_line, 1.0);
}

GlIdRasterizer::~GlIdRasterizer() {
  try {
    shared_gl_context().make_current();
  } catch (...) {
    (void)impl_.release();  // no context left to free its objects in: leave them
    return;
  }
  Impl& m = *impl_;
  glDeleteBuffers(1, &m.positions);
  glDeleteBuffers(1, &m.face_indices);
  glDeleteBuffers(1, &m.edge_indices);
  glDeleteVertexArrays(1, &m.vao);
  m.program.reset();
}

void GlIdRasterizer::move_to(const MeshGeometry& g) {
  shared_gl_context().make_current();
  Impl& m = *impl_;
  if (g.n_faces() != m.n_faces || g.n_edges() != m.edge_vertices.size())
    throw InternalError("inkline: the ID rasterizer was moved to other geometry");
  const std::vector<float> xyz = positions_relative_to(g, m.origin);
  glBindBuffer(GL_ARRAY_BUFFER, m.positions);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(xyz.size() * sizeof(float)), xyz.data());
  gl::check("moving the mesh");
}

IdImage GlIdRasterizer::render(const Camera& cam, const std::vector<FeatureEdge>& features,
                               double id_scale) {
  GlContext& context = shared_gl_context();
  context.make_current();
  Impl& m = *impl_;

  IdImage img = empty_id_image(cam, id_scale, m.n_faces);
  gl::check_size("ID image", img.width, img.height, ": lower --id-scale or --size");
  check_id_count(m.n_faces, features.size());

  // Drawn in tiles of at most tile_side px a side through one framebuffer of that size: each
  // tile keeps the whole image's viewport, shifted by whole pixels, so that every pixel is
  // rasterised exactly as in one pass; GL memory stays fixed however large the image.
  const int tile_w = std::min(img.width, m.tile_side), tile_h = std::min(img.height, m.tile_side);
  m.fbo.resize(tile_w, tile_h);
  const glm::dmat4 mvp = cam.view_projection() * glm::translate(glm::dmat4(1.0), m.origin);
  const glm::mat4 mvp_f(mvp);
  std::vector<uint32_t>& lines = m.lines;
  lines.clear();
  for (const FeatureEdge& f : features) {
    lines.push_back(m.edge_vertices[f.edge].x);
    lines.push_back(m.edge_vertices[f.edge].y);
  }
  if (!lines.empty()) {  // (the element buffer binding belongs to the vertex array)
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.edge_indices);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(lines.size() * sizeof(uint32_t)), lines.data(),
                 GL_STREAM_DRAW);
    glBindVertexArray(0);
  }
  auto draw = [&](int x0, int y0) {  // the tile whose lower left is pixel (x0, y0), GL rows
    m.fbo.bind();
    glViewport(-x0, -y0, img.width, img.height);
    gl::set_exact_state();
    glDisable(GL_LINE_SMOOTH);
    gl::Framebuffer::clear(glm::vec4(0.0f));
    m.program->use();
    glUniformMatrix4fv(m.mvp_loc, 1, GL_FALSE, glm::value_ptr(mvp_f));
    glBindVertexArray(m.vao);

    // Faces, pushed back so that their own edges win the depth test.
    glDepthFunc(GL_LESS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(tol::kFaceOffsetFactor, tol::kFaceOffsetUnits);
    glUniform1ui(m.base_loc, 1u);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.face_indices);
    glDrawElements(GL_TRIANGLES, GLsizei(m.n_faces * 3), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);

    // Feature edges, 1 px lines.
    if (!lines.empty()) {
      glDepthFunc(GL_LEQUAL);
      glLineWidth(1.0f);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.edge_indices);
      glUniform1ui(m.base_loc, img.n_faces + 1u);
      glDrawElements(GL_LINES, GLsizei(lines.size()), GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
  };

  if (tile_w == img.width && tile_h == img.height) {  // one tile: read straight into the image
    draw(0, 0);
    img.ids = gl::read_words_top_down(img.width, img.height);
    gl::check("drawing the ID image");
    return img;
  }
  img.ids.assign(size_t(img.width) * size_t(img.height), 0u);
  std::vector<uint32_t> tile(size_t(tile_w) * size_t(tile_h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int y0 = 0; y0 < img.height; y0 += tile_h)
    for (int x0 = 0; x0 < img.width; x0 += tile_w) {
      const int w = std::min(tile_w, img.width - x0), h = std::min(tile_h, img.height - y0);
      draw(x0, y0);
      glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, tile.data());
      for (int r = 0; r < h; ++r)  // GL row y0 + r is image row height - 1 - (y0 + r)
        std::copy_n(tile.begin() + ptrdiff_t(size_t(r) * size_t(w)), w,
                    img.ids.begin() + ptrdiff_t(size_t(img.height - 1 - (y0 + r)) * size_t(img.width) + size_t(x0)));
    }
  gl::check("drawing the ID image");
  return img;
}

}  // namespace inkline
