#pragma once
// OpenGL and OSMesa reached through pointers filled at run time (load_gl_api: dlopen of
// libOSMesa), so that a process which draws no OpenGL image never loads libOSMesa and the LLVM
// it pulls in (about 20 ms and 50 MiB at process start). The pointers live in namespace
// inkline and carry the GL names, so the raster code calls glClear(…) as usual and finds them
// before the header's ::glClear, which nothing links against. GL and OSMesa headers stay inside
// src/raster/; every GL or OSMesa function the raster code calls is one entry of the lists
// below (a call missing from them fails to link).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#define INKLINE_OSMESA_FUNCTIONS(X) \
  X(OSMesaCreateContextAttribs) X(OSMesaDestroyContext) X(OSMesaGetCurrentContext) \
  X(OSMesaMakeCurrent) X(OSMesaGetProcAddress)

#define INKLINE_GL_FUNCTIONS(X) \
  X(glActiveTexture) X(glAttachShader) X(glBindBuffer) X(glBindFramebuffer) \
  X(glBindRenderbuffer) X(glBindTexture) X(glBindVertexArray) X(glBufferData) \
  X(glBufferSubData) X(glCheckFramebufferStatus) X(glClear) X(glClearColor) X(glClearDepth) \
  X(glCompileShader) X(glCreateProgram) X(glCreateShader) X(glDeleteBuffers) \
  X(glDeleteFramebuffers) X(glDeleteProgram) X(glDeleteRenderbuffers) X(glDeleteShader) \
  X(glDeleteTextures) X(glDeleteVertexArrays) X(glDepthFunc) X(glDisable) X(glDrawArrays) \
  X(glDrawBuffer) X(glDrawElements) X(glEnable) X(glEnableVertexAttribArray) \
  X(glFramebufferRenderbuffer) X(glFramebufferTexture2D) X(glGenBuffers) X(glGenFramebuffers) \
  X(glGenRenderbuffers) X(glGenTextures) X(glGenVertexArrays) X(glGetError) X(glGetIntegerv) \
  X(glGetProgramInfoLog) X(glGetProgramiv) X(glGetShaderInfoLog) X(glGetShaderiv) \
  X(glGetUniformLocation) X(glLineWidth) X(glLinkProgram) X(glPixelStorei) X(glPolygonOffset) \
  X(glReadBuffer) X(glReadPixels) X(glRenderbufferStorage) X(glShaderSource) X(glTexImage2D) \
  X(glTexParameteri) X(glUniform1f) X(glUniform1i) X(glUniform1ui) X(glUniform2f) \
  X(glUniform3fv) X(glUniformMatrix4fv) X(glUseProgram) X(glVertexAttribPointer) X(glViewport)

namespace inkline {

#define INKLINE_DECLARE_POINTER(name) extern decltype(&::name) name;
INKLINE_OSMESA_FUNCTIONS(INKLINE_DECLARE_POINTER)
INKLINE_GL_FUNCTIONS(INKLINE_DECLARE_POINTER)
#undef INKLINE_DECLARE_POINTER

/// Loads libOSMesa and fills every pointer above, once per process (later calls return at
/// once). Throws InternalError naming the library or the function when either is missing.
void load_gl_api();

/// Whether load_gl_api has loaded libOSMesa in this process.
bool gl_api_loaded();

}  // namespace inkline
