#pragma once
// The OpenGL helpers every pass shares: shader programs, framebuffers, the shadow-map depth
// texture, readback into image-space rows, and the fixed state of an exact pass. GL and
// OSMesa headers stay inside src/raster/; the functions are loaded at run time (gl_api.h).
#include "raster/gl_api.h"

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::gl {

/// Throws InternalError naming `what` when GL reports an error.
void check(const char* what);

/// Throws InputError when an off-screen image `what` of width × height px exceeds the
/// OpenGL size limit ("ID image of 9000x9000 px exceeds the OpenGL limit of … px a side"),
/// followed by `hint` when given.
void check_size(const char* what, int width, int height, const std::string& hint = "");

/// The fixed state of every exact pass: no dithering, blending, multisampling or face
/// culling (integer values come out exactly); depth test on with GL_LESS.
void set_exact_state();

/// A linked vertex + fragment program (in the current context).
class Program {
 public:
  /// Compiles and links; throws InternalError with the compiler's log.
  Program(const char* vertex_src, const char* fragment_src);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const;
  GLint uniform(const char* name) const;  // its location (-1 when the program has none)

 private:
  GLuint id_ = 0;
};

/// A colour + depth framebuffer object: colour GL_RGBA8 (exact integer values), depth
/// GL_DEPTH_COMPONENT32F.
class Framebuffer {
 public:
  Framebuffer() = default;
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  void resize(int width, int height);  // no-op when the size is unchanged
  /// Binds it for drawing and reading, with the viewport over all of it.
  void bind() const;
  /// Clears the bound framebuffer to a colour and depth 1.
  static void clear(glm::vec4 colour);
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int w_ = 0, h_ = 0;
};

/// A square depth-only framebuffer drawing into a texture: the shadow map.
class DepthTexture {
 public:
  explicit DepthTexture(int side);  // nearest filtering, clamped to the edge
  ~DepthTexture();
  DepthTexture(const DepthTexture&) = delete;
  DepthTexture& operator=(const DepthTexture&) = delete;

  /// Binds it for drawing, viewport over all of it, and clears the depth to 1.
  void bind_and_clear() const;
  /// Binds the texture to texture unit `unit`, for a shader to sample.
  void bind_texture(int unit) const;
  int side() const { return side_; }

 private:
  GLuint fbo_ = 0, texture_ = 0;
  int side_ = 0;
};

/// The bound framebuffer's RGBA8 colour in image-space rows (row 0 at the top, as GL's rows
/// run bottom-up): each pixel as 4 bytes, or as the little-endian 32-bit word they spell.
std::vector<glm::u8vec4> read_rgba_top_down(int width, int height);
std::vector<uint32_t> read_words_top_down(int width, int height);

/// The ID program's sources: attribute 0 = position, uniforms mvp and base; each fragment
/// gets ID = base + the index of its primitive in the draw call, written as RGBA bytes so that
/// the word read_words_top_down reads back is the ID itself. The ID reference image and the
/// direction image's face IDs draw with it.
extern const char* const kIdVertexShader;
extern const char* const kIdFragmentShader;

}  // namespace inkline::gl
