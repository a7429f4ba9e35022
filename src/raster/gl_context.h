#pragma once
// An off-screen OpenGL 3.3 core context (OSMesa, llvmpipe) rendering into framebuffer
// objects. OSMesa and GL headers stay inside src/raster/.
#include <memory>

namespace inkline {

class GlContext {
 public:
  GlContext();  // throws InternalError when no context can be made
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  void make_current();
  /// Largest framebuffer side the implementation accepts [px].
  int max_size() const { return max_size_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int max_size_ = 0;
};

/// The process-wide context (OSMesa contexts are costly to make; one serves every image).
GlContext& shared_gl_context();

}  // namespace inkline
