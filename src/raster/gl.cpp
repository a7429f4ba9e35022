#include "raster/gl.h"

#include <algorithm>
#include <bit>

#include "core/errors.h"
#include "raster/gl_context.h"

namespace inkline::gl {

const char* const kIdVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); }
)";
const char* const kIdFragmentShader = R"(#version 330 core
uniform uint base;
out vec4 color;
void main() {
  uint id = base + uint(gl_PrimitiveID);
  color = vec4(uvec4(id & 255u, (id >> 8) & 255u, (id >> 16) & 255u, id >> 24)) / 255.0;
}
)";

static_assert(std::endian::native == std::endian::little,
              "ID bytes are read back as little-endian words");

namespace {

GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw InternalError(std::string("inkline: shader does not compile: ") + log);
  }
  return s;
}

// Reads the bound framebuffer (rows bottom-up) straight into the result and turns the rows
// over in place: one buffer, no second copy.
template <class Pixel>
std::vector<Pixel> read_top_down(int width, int height) {
  static_assert(sizeof(Pixel) == 4, "one RGBA8 pixel");
  std::vector<Pixel> out(size_t(width) * size_t(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(out.begin() + ptrdiff_t(size_t(y) * size_t(width)),
                     out.begin() + ptrdiff_t(size_t(y + 1) * size_t(width)),
                     out.begin() + ptrdiff_t(size_t(height - 1 - y) * size_t(width)));
  return out;
}

}  // namespace

void check(const char* what) {
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR)
    throw InternalError(std::string("inkline: OpenGL error ") + std::to_string(err) + " in " + what);
}

void check_size(const char* what, int width, int height, const std::string& hint) {
  const int limit = shared_gl_context().max_size();
  if (width <= limit && height <= limit) return;
  throw InputError(std::string(what) + " of " + std::to_string(width) + "x" +
                   std::to_string(height) + " px exceeds the OpenGL limit of " +
                   std::to_string(limit) + " px a side" + hint);
}

void set_exact_state() {
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glDisable(GL_MULTISAMPLE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
}

Program::Program(const char* vertex_src, const char* fragment_src) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_src);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src);
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw InternalError(std::string("inkline: shader program does not link: ") + log);
  }
}

Program::~Program() { glDeleteProgram(id_); }

void Program::use() const { glUseProgram(id_); }

GLint Program::uniform(const char* name) const { return glGetUniformLocation(id_, name); }

Framebuffer::~Framebuffer() {
  if (fbo_) {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteRenderbuffers(1, &depth_);
  }
}

void Framebuffer::resize(int width, int height) {
  if (width == w_ && height == h_ && fbo_) return;
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_);
    glGenRenderbuffers(1, &depth_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw InternalError("inkline: framebuffer of " + std::to_string(width) + "x" +
                        std::to_string(height) + " is incomplete");
  w_ = width;
  h_ = height;
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w_, h_);
}

void Framebuffer::clear(glm::vec4 c) {
  glClearColor(c.r, c.g, c.b, c.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

DepthTexture::DepthTexture(int side) : side_(side) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, side, side, 0, GL_DEPTH_COMPONENT,
               GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw InternalError("inkline: shadow-map framebuffer is incomplete");
}

DepthTexture::~DepthTexture() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
}

void DepthTexture::bind_and_clear() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, side_, side_);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void DepthTexture::bind_texture(int unit) const {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, texture_);
}

std::vector<glm::u8vec4> read_rgba_top_down(int width, int height) {
  return read_top_down<glm::u8vec4>(width, height);
}

std::vector<uint32_t> read_words_top_down(int width, int height) {
  return read_top_down<uint32_t>(width, height);
}

}  // namespace inkline::gl
