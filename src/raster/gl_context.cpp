#include "raster/gl_context.h"

#include <algorithm>
#include <vector>

#include "core/errors.h"
#include "raster/gl.h"

namespace inkline {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> dummy = std::vector<unsigned char>(4);  // 1×1 default buffer
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 0,
                         OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw InternalError("inkline: could not create an OSMesa OpenGL 3.3 context");
  make_current();
  GLint dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size_);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  max_size_ = std::min({max_size_, dims[0], dims[1]});
}

GlContext::~GlContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void GlContext::make_current() {
  if (OSMesaGetCurrentContext() == impl_->ctx) return;
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw InternalError("inkline: could not make the OSMesa context current");
}

GlContext& shared_gl_context() {
  // Never destroyed: renderers held in other statics may outlive any destruction order.
  static GlContext* context = new GlContext;
  return *context;
}

namespace gl {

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

static GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw InternalError(std::string("inkline: shader does not compile: ") + log);
  }
  return s;
}

GLuint make_program(const char* vertex_src, const char* fragment_src) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_src);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src);
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw InternalError(std::string("inkline: shader program does not link: ") + log);
  }
  return p;
}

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

}  // namespace gl
}  // namespace inkline
