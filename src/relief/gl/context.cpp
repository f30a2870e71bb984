#include "relief/gl/context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/log.hpp"
#include "relief/gl/debug.hpp"

namespace relief::gl {

namespace {

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "(unknown)";
}

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(code);
  }
}

bool has_extension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view all(list);
  std::size_t start = 0;
  while (start < all.size()) {
    std::size_t end = all.find(' ', start);
    if (end == std::string_view::npos) end = all.size();
    if (all.substr(start, end - start) == name) return true;
    start = end + 1;
  }
  return false;
}

// Picks the first hardware EGL device. Mesa also lists a software device (EGL_MESA_device_software):
// it is taken only when `allow_software`, so that by default llvmpipe is reached through the
// surfaceless platform and a GPU through the device platform.
EGLDisplay open_device_display(bool allow_software) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_device") ||
      !has_extension(client, "EGL_EXT_device_enumeration")) {
    return EGL_NO_DISPLAY;
  }
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  eglQueryDevicesEXT(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices) {
    const char* extensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
    if (!allow_software && has_extension(extensions, "EGL_MESA_device_software")) continue;
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay open_surfaceless_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless")) return EGL_NO_DISPLAY;
  EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
  return EGL_NO_DISPLAY;
}

}  // namespace

void Context::finish_setup(const std::string& platform) {
  info_.vendor = gl_string(GL_VENDOR);
  info_.renderer = gl_string(GL_RENDERER);
  info_.version = gl_string(GL_VERSION);
  info_.platform = platform;
  const int version = epoxy_gl_version();
  if (version < 45 || epoxy_is_desktop_gl() == 0) {
    throw Error("OpenGL 4.5 core is required, but the " + platform + " context offers OpenGL " +
                info_.version + " (" + info_.renderer + ")");
  }
  install_debug_output();
  log::debug("OpenGL " + info_.version + " on " + info_.renderer + " through " + platform);
  const RenderLimits limits = query_render_limits();
  log::debug("limits: GL_MAX_TEXTURE_SIZE " + std::to_string(limits.max_texture_size) +
             ", GL_MAX_RENDERBUFFER_SIZE " + std::to_string(limits.max_renderbuffer_size) +
             ", GL_MAX_FRAMEBUFFER_WIDTH/HEIGHT " + std::to_string(limits.max_framebuffer_width) + "/" +
             std::to_string(limits.max_framebuffer_height) + ", GL_MAX_SAMPLES " +
             std::to_string(limits.max_samples));
}

RenderLimits query_render_limits() {
  RenderLimits limits;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limits.max_texture_size);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limits.max_renderbuffer_size);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &limits.max_framebuffer_width);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &limits.max_framebuffer_height);
  glGetIntegerv(GL_MAX_SAMPLES, &limits.max_samples);
  return limits;
}

int max_renderbuffer_samples(unsigned internal_format) {
  GLint count = 0;
  glGetInternalformativ(GL_RENDERBUFFER, internal_format, GL_NUM_SAMPLE_COUNTS, 1, &count);
  if (count <= 0) return 0;
  std::vector<GLint> counts(static_cast<std::size_t>(count));
  glGetInternalformativ(GL_RENDERBUFFER, internal_format, GL_SAMPLES, count, counts.data());
  return *std::max_element(counts.begin(), counts.end());
}

namespace {
void require_at_most(const std::string& name, int value, const char* limit_name, int limit) {
  if (value > limit) {
    throw Error(name + " " + std::to_string(value) + " exceeds this driver's " + limit_name + " = " +
                std::to_string(limit));
  }
}
}  // namespace

void require_image_size(const RenderLimits& limits, const std::string& name, int value, ImageAxis axis) {
  require_at_most(name, value, "GL_MAX_TEXTURE_SIZE", limits.max_texture_size);
  if (axis == ImageAxis::width)
    require_at_most(name, value, "GL_MAX_FRAMEBUFFER_WIDTH", limits.max_framebuffer_width);
  else
    require_at_most(name, value, "GL_MAX_FRAMEBUFFER_HEIGHT", limits.max_framebuffer_height);
}

void require_renderbuffer_size(const RenderLimits& limits, const std::string& name, int value,
                               ImageAxis axis) {
  require_at_most(name, value, "GL_MAX_RENDERBUFFER_SIZE", limits.max_renderbuffer_size);
  require_image_size(limits, name, value, axis);
}

bool hardware_gpu_listed() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_device_enumeration")) return false;
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return false;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  eglQueryDevicesEXT(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices)
    if (!has_extension(eglQueryDeviceStringEXT(device, EGL_EXTENSIONS), "EGL_MESA_device_software"))
      return true;
  return false;
}

bool is_software_renderer(std::string_view renderer) {
  for (std::string_view name : {"llvmpipe", "softpipe", "SwiftShader", "swrast", "Software Rasterizer"})
    if (renderer.find(name) != std::string_view::npos) return true;
  return false;
}

HeadlessContext::HeadlessContext() {
  previous_display_ = eglGetCurrentDisplay();
  previous_context_ = eglGetCurrentContext();
  const char* forced = std::getenv("RELIEF_EGL_PLATFORM");
  const std::string choice = forced ? forced : "";
  if (!choice.empty() && choice != "device" && choice != "surfaceless") {
    throw Error("RELIEF_EGL_PLATFORM='" + choice + "' is not one of: device, surfaceless");
  }
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
  if (choice != "surfaceless") {
    display = open_device_display(choice == "device");
    platform = "EGL device";
  }
  if (display == EGL_NO_DISPLAY && choice != "device") {
    display = open_surfaceless_display();
    platform = "EGL surfaceless";
  }
  if (display == EGL_NO_DISPLAY) {
    throw Error(
        "no headless EGL display: neither the EGL device platform nor Mesa's surfaceless platform is "
        "available (" +
        egl_error_name(eglGetError()) + "); install libegl-mesa0 and libgl1-mesa-dri");
  }
  display_ = display;
  if (!eglBindAPI(EGL_OPENGL_API))
    throw Error("eglBindAPI(EGL_OPENGL_API) failed: " + egl_error_name(eglGetError()));

  const EGLint core_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    4,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_CONTEXT_OPENGL_DEBUG,
                                    EGL_TRUE,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, core_attributes);
  if (context == EGL_NO_CONTEXT) {
    // Learn which version the driver does offer, so that the error can name it.
    const EGLint any_attributes[] = {EGL_NONE};
    EGLContext fallback = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, any_attributes);
    std::string found = "none";
    if (fallback != EGL_NO_CONTEXT && eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, fallback)) {
      found = gl_string(GL_VERSION) + " (" + gl_string(GL_RENDERER) + ")";
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, fallback);
    }
    eglTerminate(display);
    throw Error("OpenGL 4.5 core is required, but the " + platform + " display offers only OpenGL " + found);
  }
  context_ = context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    const std::string error = egl_error_name(eglGetError());
    eglDestroyContext(display, context);
    eglTerminate(display);
    throw Error("eglMakeCurrent without a surface failed: " + error);
  }
  try {
    finish_setup(platform);
  } catch (...) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, context);
    eglTerminate(display);
    throw;
  }
}

HeadlessContext::~HeadlessContext() {
  auto display = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
  // Displays are shared per platform, so terminating one another context still uses would break it.
  if (previous_context_ == EGL_NO_CONTEXT) eglTerminate(display);
  if (previous_context_ != EGL_NO_CONTEXT) {
    eglMakeCurrent(static_cast<EGLDisplay>(previous_display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                   static_cast<EGLContext>(previous_context_));
  }
}

namespace {
std::string last_glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}
}  // namespace

bool display_available() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland)) return false;
  if (!glfwInit()) return false;
  glfwTerminate();
  return true;
}

WindowContext::WindowContext(const WindowDesc& desc) {
  if (!glfwInit()) throw Error("cannot open a window: " + last_glfw_error());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, desc.samples > 1 ? desc.samples : 0);
  window_ = glfwCreateWindow(desc.width, desc.height, desc.title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = last_glfw_error();
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    std::string found = "none";
    if (GLFWwindow* probe = glfwCreateWindow(16, 16, "probe", nullptr, nullptr)) {
      glfwMakeContextCurrent(probe);
      found = gl_string(GL_VERSION) + " (" + gl_string(GL_RENDERER) + ")";
      glfwDestroyWindow(probe);
    }
    glfwTerminate();
    throw Error("OpenGL 4.5 core is required, but the window system offers only OpenGL " + found + ": " +
                reason);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(desc.vsync ? 1 : 0);
  try {
    finish_setup("GLFW window");
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
}

WindowContext::~WindowContext() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

}  // namespace relief::gl
