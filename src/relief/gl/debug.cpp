#include "relief/gl/debug.hpp"

#include <epoxy/gl.h>

#include <string>

#include "relief/core/error.hpp"
#include "relief/core/log.hpp"

namespace relief::gl {

namespace {
void GLAPIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                 const GLchar* message, const void* /*user*/) {
  std::string text = "GL: " + std::string(message, length >= 0 ? static_cast<std::size_t>(length)
                                                               : std::char_traits<char>::length(message));
  text += " (id " + std::to_string(id) + ")";
  if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
    log::debug(text);  // Program reports compile errors itself, mapped to file and line
  } else if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) {
    log::error(text);
  } else if (severity == GL_DEBUG_SEVERITY_MEDIUM) {
    log::warning(text);
  } else {
    log::debug(text);
  }
}
}  // namespace

void install_debug_output() {
  if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // messages arrive on the call that caused them
  glDebugMessageCallback(on_debug_message, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

void check_errors(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw Error(std::string(what) + " failed with GL error 0x" + [&] {
      char buffer[16];
      std::snprintf(buffer, sizeof buffer, "%04x", error);
      return std::string(buffer);
    }());
}

void finish() {
  glFinish();
}

void bind_window_framebuffer(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
}

}  // namespace relief::gl
