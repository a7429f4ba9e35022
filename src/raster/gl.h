#pragma once
// GL declarations for src/raster/ only.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace inkline::gl {

/// Compiles and links a vertex + fragment program; throws InternalError with the log.
GLuint make_program(const char* vertex_src, const char* fragment_src);

/// Throws InternalError naming `what` when GL reports an error.
void check(const char* what);

/// Throws InputError when an off-screen image `what` of width × height px exceeds the
/// OpenGL size limit ("ID image of 9000x9000 px exceeds the OpenGL limit of … px a side"),
/// followed by `hint` when given.
void check_size(const char* what, int width, int height, const std::string& hint = "");

/// The fixed state of every exact pass: no dithering, blending, multisampling or face
/// culling (integer values come out exactly); depth test on with GL_LESS.
void set_exact_state();

/// A colour + depth framebuffer object of the given size, bound for drawing and reading.
/// Colour GL_RGBA8 (exact integer IDs), depth GL_DEPTH_COMPONENT32F.
class Framebuffer {
 public:
  Framebuffer() = default;
  ~Framebuffer();
  void resize(int width, int height);  // no-op when the size is unchanged
  void bind() const;
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace inkline::gl
