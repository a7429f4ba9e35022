#include "raster/gl_context.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "core/errors.h"
#include "raster/gl.h"

namespace inkline {

struct GlContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> dummy = std::vector<unsigned char>(4);  // 1×1 default buffer
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  load_gl_api();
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

void draw_gl_on_calling_thread() { setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); }

GlContext& shared_gl_context() {
  // Never destroyed: renderers held in other statics may outlive any destruction order.
  static GlContext* context = new GlContext;
  return *context;
}

}  // namespace inkline
