#include "raster/tone_image.h"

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

const char* kShadowVs = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); }
)";
const char* kShadowFs = R"(#version 330 core
void main() {}
)";

const char* kToneVs = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat4 light_mvp;
out vec3 p;
out vec3 n;
out vec4 light_clip;
void main() {
  p = position;
  n = normal;
  light_clip = light_mvp * vec4(position, 1.0);
  gl_Position = mvp * vec4(position, 1.0);
}
)";
// Shadow lookup with a slope-scaled bias (larger where the light grazes the surface), on top
// of the polygon offset the shadow pass already applied.
const char* kToneFs = R"(#version 330 core
in vec3 p;
in vec3 n;
in vec4 light_clip;
uniform vec3 eye;          // model coordinates (perspective)
uniform vec3 view_dir;     // model coordinates (orthographic)
uniform int ortho;
uniform vec3 light;        // unit, towards the light; zero = no light
uniform float ambient;
uniform int shadows;
uniform sampler2D shadow_map;
uniform float bias_const;
uniform float bias_slope;
uniform float min_cos_light;  // the slope term's n·l is held above this
uniform float max_tan_light;  // and its tan(angle) below this
out vec4 color;
void main() {
  vec3 nn = normalize(n);
  vec3 to_eye = ortho == 1 ? -view_dir : eye - p;
  if (dot(nn, to_eye) < 0.0) nn = -nn;
  float ndl = max(dot(nn, light), 0.0);
  float lit = 1.0;
  if (shadows == 1 && ndl > 0.0) {
    vec3 s = light_clip.xyz / light_clip.w * 0.5 + 0.5;
    if (all(greaterThanEqual(s, vec3(0.0))) && all(lessThanEqual(s, vec3(1.0)))) {
      float tan_t = sqrt(max(1.0 - ndl * ndl, 0.0)) / max(ndl, min_cos_light);
      float bias = bias_const + bias_slope * min(tan_t, max_tan_light);
      if (s.z - bias > texture(shadow_map, s.xy).r) lit = 0.0;
    }
  }
  float tone = ambient + (1.0 - ambient) * ndl * lit;
  color = vec4(tone, 0.0, 0.0, 1.0);
}
)";

}  // namespace

struct ToneRenderer::Impl {
  Impl(const ShadedMesh& m, const ToneOptions& o)
      : opt(o), mesh(m), shadow_program(kShadowVs, kShadowFs), tone_program(kToneVs, kToneFs),
        shadow_map(std::clamp(o.shadow_map_px, 1, shared_gl_context().max_size())) {
    opt.shadow_map_px = shadow_map.side();
  }
  ToneOptions opt;
  const ShadedMesh& mesh;
  gl::Program shadow_program, tone_program;
  gl::DepthTexture shadow_map;
  gl::Framebuffer fbo;
};

ToneRenderer::ToneRenderer(const ShadedMesh& mesh, const ToneOptions& opt) {
  shared_gl_context().make_current();
  impl_ = std::make_unique<Impl>(mesh, opt);
  gl::check("making the tone renderer");
}

ToneRenderer::~ToneRenderer() {
  try {
    shared_gl_context().make_current();
  } catch (...) {
    (void)impl_.release();  // no context left to free its objects in: leave them
    return;
  }
  impl_.reset();
}

ToneImage ToneRenderer::render(const Camera& cam, glm::dvec3 light_dir) {
  GlContext& context = shared_gl_context();
  context.make_current();
  Impl& m = *impl_;
  gl::check_size("tone image", cam.width, cam.height);
  const double light_len = glm::length(light_dir);
  const glm::dvec3 l = light_len > 0.0 ? light_dir / light_len : glm::dvec3(0.0);
  const glm::dmat4 to_world = glm::translate(glm::dmat4(1.0), m.mesh.origin());

  gl::set_exact_state();

  // Shadow map: orthographic view along the light enclosing the bounding sphere (model
  // coordinates are centred on it).
  const bool shadows = m.opt.shadows && light_len > 0.0;
  glm::dmat4 light_mvp(1.0);
  if (shadows) {
    const double r = std::max(m.mesh.radius(), tol::kMinShadowBoxRadius) * tol::kDepthRangeMargin;
    const glm::dvec3 up = std::abs(l.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    light_mvp = glm::ortho(-r, r, -r, r, 0.0, 4.0 * r) * glm::lookAt(l * (2.0 * r), glm::dvec3(0.0), up);
    m.shadow_map.bind_and_clear();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(tol::kShadowOffsetFactor, tol::kShadowOffsetUnits);
    m.shadow_program.use();
    const glm::mat4 f(light_mvp);
    glUniformMatrix4fv(m.shadow_program.uniform("mvp"), 1, GL_FALSE, glm::value_ptr(f));
    m.mesh.draw();
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  // Tone pass at the output resolution; alpha 0 marks the background.
  m.fbo.resize(cam.width, cam.height);
  m.fbo.bind();
  gl::Framebuffer::clear(glm::vec4(1.0f, 1.0f, 1.0f, 0.0f));
  const gl::Program& p = m.tone_program;
  p.use();
  const glm::mat4 mvp(cam.view_projection() * to_world), lmvp(light_mvp);
  glUniformMatrix4fv(p.uniform("mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniformMatrix4fv(p.uniform("light_mvp"), 1, GL_FALSE, glm::value_ptr(lmvp));
  const glm::vec3 eye(cam.eye - m.mesh.origin()), vd(cam.view_dir()), lf(l);
  glUniform3fv(p.uniform("eye"), 1, glm::value_ptr(eye));
  glUniform3fv(p.uniform("view_dir"), 1, glm::value_ptr(vd));
  glUniform1i(p.uniform("ortho"), cam.orthographic ? 1 : 0);
  glUniform3fv(p.uniform("light"), 1, glm::value_ptr(lf));
  glUniform1f(p.uniform("ambient"), float(m.opt.ambient));
  glUniform1i(p.uniform("shadows"), shadows ? 1 : 0);
  // One shadow-map texel, in the map's [0, 1] depth units (its depth range is 4r, its width 2r).
  const double texel_depth = 0.5 / m.opt.shadow_map_px;
  glUniform1f(p.uniform("bias_const"), float(tol::kShadowBiasTexels * texel_depth));
  glUniform1f(p.uniform("bias_slope"), float(tol::kShadowBiasSlopeTexels * texel_depth));
  glUniform1f(p.uniform("min_cos_light"), float(tol::kShadowMinCosLight));
  glUniform1f(p.uniform("max_tan_light"), float(tol::kShadowMaxTanLight));
  m.shadow_map.bind_texture(0);
  glUniform1i(p.uniform("shadow_map"), 0);
  m.mesh.draw();
  const std::vector<glm::u8vec4> rgba = gl::read_rgba_top_down(cam.width, cam.height);
  gl::check("drawing the tone image");

  ToneImage img;
  img.width = cam.width;
  img.height = cam.height;
  img.tone.resize(rgba.size());
  img.object.resize(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) {
    img.object[i] = rgba[i].a != 0;
    img.tone[i] = img.object[i] ? rgba[i].r : 255;
  }
  return img;
}

}  // namespace inkline
