#pragma once

#include <memory>
#include <string>
#include <string_view>

struct GLFWwindow;

namespace relief::gl {

struct ContextInfo {
  std::string vendor;
  std::string renderer;
  std::string version;
  std::string platform;  // "EGL device", "EGL surfaceless", "GLFW window"
};

// An OpenGL 4.5 core context, current on the creating thread for its whole life. Both back ends install
// KHR_debug output into our log and refuse older versions with an error naming the version found.
class Context {
 public:
  virtual ~Context() = default;
  const ContextInfo& info() const { return info_; }

 protected:
  void finish_setup(const std::string& platform);
  ContextInfo info_;
};

// Whether EGL lists a hardware device (one without EGL_MESA_device_software), asked without making a
// display or context (about 10 ms on llvmpipe, against ~0.1 s for a context): how the commands that
// need no GL for their CPU path decide --path auto.
bool hardware_gpu_listed();
// Whether a context's GL_RENDERER names a software rasteriser (llvmpipe, softpipe, SwiftShader, ...).
bool is_software_renderer(std::string_view renderer);

// Headless: no window, no display. Tries the EGL device platform (a GPU driver), then Mesa's surfaceless
// platform (llvmpipe). RELIEF_EGL_PLATFORM=device|surfaceless forces one.
class HeadlessContext final : public Context {
 public:
  HeadlessContext();
  ~HeadlessContext() override;
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  // The context current before this one, made current again on destruction (nested contexts in tests).
  void* previous_display_ = nullptr;
  void* previous_context_ = nullptr;
};

struct WindowDesc {
  int width = 1280;
  int height = 720;
  std::string title = "Relief";
  bool vsync = true;
  int samples = 4;  // multisampling of the window's framebuffer; 1 turns it off
};

class WindowContext final : public Context {
 public:
  explicit WindowContext(const WindowDesc& desc);
  ~WindowContext() override;
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  GLFWwindow* window() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

// What the current context's driver can render into: checked before drawing, so that a request beyond it
// is refused with the option and the limit named rather than with an incomplete framebuffer.
struct RenderLimits {
  int max_texture_size = 0;        // GL_MAX_TEXTURE_SIZE
  int max_renderbuffer_size = 0;   // GL_MAX_RENDERBUFFER_SIZE
  int max_framebuffer_width = 0;   // GL_MAX_FRAMEBUFFER_WIDTH
  int max_framebuffer_height = 0;  // GL_MAX_FRAMEBUFFER_HEIGHT
  int max_samples = 0;             // GL_MAX_SAMPLES
};
RenderLimits query_render_limits();

// The largest sample count the driver offers for renderbuffers of `internal_format` (a GLenum), which can
// be below GL_MAX_SAMPLES (llvmpipe's depth formats); 0 when the format cannot be multisampled.
int max_renderbuffer_samples(unsigned internal_format);

// Throws relief::Error when `value`, called `name` in the message ("--width"), is larger than a texture
// and a framebuffer may be along that axis: "--width 20000 exceeds this driver's GL_MAX_TEXTURE_SIZE =
// 16384".
enum class ImageAxis { width, height };
void require_image_size(const RenderLimits& limits, const std::string& name, int value, ImageAxis axis);
// The same for a renderbuffer (a multisampled target) of that size.
void require_renderbuffer_size(const RenderLimits& limits, const std::string& name, int value,
                               ImageAxis axis);

// True when a windowing system can be reached (an X11 or Wayland display is set and GLFW starts).
bool display_available();

}  // namespace relief::gl
