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

/// Asks llvmpipe to draw on the thread that calls OpenGL, with no rasterizer threads of its
/// own (LP_NUM_THREADS=0), for a run whose own threads keep every core busy: its threads would
/// only take turns with them. The images are the same either way. Takes effect only before
/// the context is first made, and never over an LP_NUM_THREADS the environment sets.
void draw_gl_on_calling_thread();

}  // namespace inkline
