#pragma once
// The OSMesa and OpenGL entry points the rasterizer calls, loaded from libOSMesa the first time a
// backend asks: Mesa pulls in LLVM (tens of MB, tens of ms), which a process that only ray-casts or
// never renders should not pay at start.
#define GL_GLEXT_PROTOTYPES  // only for the functions' types below; nothing links against libOSMesa
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

namespace mapsim::osmesa {

// clang-format off
#define MAPSIM_OSMESA_FUNCTIONS(X)                                           \
  X(OSMesaCreateContextAttribs) X(OSMesaDestroyContext) X(OSMesaMakeCurrent) \
  X(OSMesaGetProcAddress)
#define MAPSIM_GL_FUNCTIONS(X)                                                                      \
  X(glAttachShader) X(glBindBuffer) X(glBindFramebuffer) X(glBindRenderbuffer) X(glBindVertexArray) \
  X(glBufferData) X(glCheckFramebufferStatus) X(glClearBufferfv) X(glClearBufferuiv)                \
  X(glClipControl) X(glCompileShader) X(glCreateProgram) X(glCreateShader) X(glDeleteFramebuffers)  \
  X(glDeleteRenderbuffers) X(glDepthFunc) X(glDisable) X(glDrawElements) X(glEnable)                \
  X(glEnableVertexAttribArray) X(glFramebufferRenderbuffer) X(glGenBuffers) X(glGenFramebuffers)    \
  X(glGenRenderbuffers) X(glGenVertexArrays) X(glGetError) X(glGetProgramInfoLog) X(glGetProgramiv) \
  X(glGetShaderInfoLog) X(glGetShaderiv) X(glGetUniformLocation) X(glLinkProgram) X(glPixelStorei)  \
  X(glReadPixels) X(glRenderbufferStorage) X(glShaderSource) X(glUniformMatrix4fv) X(glUseProgram)  \
  X(glVertexAttribPointer) X(glViewport)
// clang-format on

struct Api {
#define MAPSIM_OSMESA_MEMBER(name) decltype(&::name) name = nullptr;
  MAPSIM_OSMESA_FUNCTIONS(MAPSIM_OSMESA_MEMBER)
  MAPSIM_GL_FUNCTIONS(MAPSIM_OSMESA_MEMBER)
#undef MAPSIM_OSMESA_MEMBER
};

// Loads libOSMesa once per process; throws mapsim::Error naming the library if it cannot.
const Api& api();

}  // namespace mapsim::osmesa
