#include "raster/direction_image.h"

#include <cmath>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/errors.h"
#include "core/math.h"
#include "core/tolerances.h"
#include "raster/gl.h"
#include "raster/gl_context.h"

namespace inkline {
namespace {

const char* kVs = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
out vec3 p;
out vec3 n;
void main() {
  p = position;
  n = normal;
  gl_Position = mvp * vec4(position, 1.0);
}
)";
// The image-space derivative of the projection along d = cross(n, v), exactly:
// d(ndc)/dt = (dc.xy · c.w − c.xy · dc.w) / c.w², with c = mvp·(p, 1), dc = mvp·(d, 0).
// The angle is written as 16 bits in red and green; blue 255 = defined.
const char* kFs = R"(#version 330 core
in vec3 p;
in vec3 n;
uniform mat4 mvp;
uniform vec3 eye;
uniform vec3 view_dir;
uniform int ortho;
uniform vec2 size;
uniform float min_projected;
out vec4 color;
void main() {
  vec3 nn = normalize(n);
  vec3 v = ortho == 1 ? -view_dir : normalize(eye - p);
  if (dot(nn, v) < 0.0) nn = -nn;
  vec3 d = cross(nn, v);
  vec4 c = mvp * vec4(p, 1.0);
  vec4 dc = mvp * vec4(d, 0.0);
  vec2 dn = (dc.xy * c.w - c.xy * dc.w) / (c.w * c.w);
  vec2 s = dn * 0.5 * size;   // screen, y up
  float a = 0.0;
  float ok = 0.0;
  if (length(s) > min_projected) {
    a = degrees(atan(s.y, s.x));
    if (a > 90.0) a -= 180.0;
    if (a < -90.0) a += 180.0;
    ok = 1.0;
  }
  uint q = uint(clamp(round((a + 90.0) / 180.0 * 65535.0), 0.0, 65535.0));
  color = vec4(float(q & 255u) / 255.0, float(q >> 8) / 255.0, ok, 1.0);
}
)";

}  // namespace

glm::dvec2 DirectionImage::vector_at(int x, int y) const {
  const double a = radians(double(at(x, y)));
  return {std::cos(a), -std::sin(a)};
}

struct DirectionRenderer::Impl {
  explicit Impl(const ShadedMesh& m) : mesh(m), program(kVs, kFs) {}
  const ShadedMesh& mesh;
  gl::Program program;
  std::unique_ptr<gl::Program> faces;  // made when first asked for
  gl::Framebuffer fbo;
};

DirectionRenderer::DirectionRenderer(const ShadedMesh& mesh) {
  shared_gl_context().make_current();
  impl_ = std::make_unique<Impl>(mesh);
}

DirectionRenderer::~DirectionRenderer() {
  try {
    shared_gl_context().make_current();
  } catch (...) {
    (void)impl_.release();  // no context left to free its objects in: leave them
    return;
  }
  impl_.reset();
}

DirectionImage DirectionRenderer::render(const Camera& cam, bool with_faces) {
  GlContext& context = shared_gl_context();
  context.make_current();
  Impl& m = *impl_;
  gl::check_size("direction image", cam.width, cam.height);
  m.fbo.resize(cam.width, cam.height);
  m.fbo.bind();
  gl::set_exact_state();
  gl::Framebuffer::clear(glm::vec4(0.0f));
  const gl::Program& p = m.program;
  p.use();
  const glm::mat4 mvp(cam.view_projection() * glm::translate(glm::dmat4(1.0), m.mesh.origin()));
  const glm::vec3 eye(cam.eye - m.mesh.origin()), vd(cam.view_dir());
  glUniformMatrix4fv(p.uniform("mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform3fv(p.uniform("eye"), 1, glm::value_ptr(eye));
  glUniform3fv(p.uniform("view_dir"), 1, glm::value_ptr(vd));
  glUniform1i(p.uniform("ortho"), cam.orthographic ? 1 : 0);
  glUniform2f(p.uniform("size"), float(cam.width), float(cam.height));
  glUniform1f(p.uniform("min_projected"), float(tol::kDirectionMinProjected));
  m.mesh.draw();
  const std::vector<glm::u8vec4> rgba = gl::read_rgba_top_down(cam.width, cam.height);
  gl::check("drawing the direction image");

  DirectionImage img;
  img.width = cam.width;
  img.height = cam.height;
  img.angle_deg.resize(rgba.size(), 0.0f);
  for (size_t i = 0; i < rgba.size(); ++i)
    if (rgba[i].a != 0 && rgba[i].b != 0)
      img.angle_deg[i] = float((rgba[i].r + 256.0 * rgba[i].g) / 65535.0 * 180.0 - 90.0);
  if (with_faces) {
    if (!m.faces) m.faces = std::make_unique<gl::Program>(gl::kIdVertexShader, gl::kIdFragmentShader);
    gl::Framebuffer::clear(glm::vec4(0.0f));
    m.faces->use();
    glUniformMatrix4fv(m.faces->uniform("mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform1ui(m.faces->uniform("base"), 1u);  // face f → f + 1 (ShadedMesh draws them in order)
    m.mesh.draw();
    img.face_ids = gl::read_words_top_down(cam.width, cam.height);
    gl::check("drawing the face image");
    if (img.face_ids.size() != size_t(cam.width) * size_t(cam.height))
      throw InternalError("inkline: face image of the wrong size");
  }
  return img;
}

}  // namespace inkline
