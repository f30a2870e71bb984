#include "relief/render/offscreen_target.hpp"

#include <algorithm>
#include <string>

#include "relief/core/error.hpp"
#include "relief/gl/context.hpp"
#include "relief/gl/debug.hpp"

namespace relief::render {

namespace {
constexpr int max_target_size = 16384;

gl::TextureDesc colour_desc(int width, int height) {
  gl::TextureDesc desc;
  desc.internal_format = GL_RGBA8;
  desc.width = width;
  desc.height = height;
  return desc;
}

void flip_rows(ImageRgba8& image) {
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height / 2; ++y) {
    auto top = image.pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row);
    auto bottom = image.pixels.begin() +
                  static_cast<std::ptrdiff_t>(static_cast<std::size_t>(image.height - 1 - y) * row);
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(row), bottom);
  }
}

void require_within(const std::string& name, int value, int low, int high) {
  if (value < low || value > high) {
    throw Error(name + " " + std::to_string(value) + " is outside [" + std::to_string(low) + ", " +
                std::to_string(high) + "]");
  }
}
}  // namespace

void require_target_fits(int width, int height, int samples, const TargetNames& names) {
  require_within(names.width, width, 1, max_target_size);
  require_within(names.height, height, 1, max_target_size);
  require_within(names.samples, samples, 1, 16);
  const gl::RenderLimits limits = gl::query_render_limits();
  // The resolve target is a texture; the multisampled one is made of renderbuffers.
  gl::require_image_size(limits, names.width, width, gl::ImageAxis::width);
  gl::require_image_size(limits, names.height, height, gl::ImageAxis::height);
  if (samples == 1) return;
  gl::require_renderbuffer_size(limits, names.width, width, gl::ImageAxis::width);
  gl::require_renderbuffer_size(limits, names.height, height, gl::ImageAxis::height);
  if (samples > limits.max_samples) {
    throw Error(names.samples + " " + std::to_string(samples) +
                " exceeds this driver's GL_MAX_SAMPLES = " + std::to_string(limits.max_samples));
  }
  for (const auto& [format, format_name] :
       {std::pair{GLenum{GL_RGBA8}, "GL_RGBA8"},
        std::pair{GLenum{GL_DEPTH_COMPONENT24}, "GL_DEPTH_COMPONENT24"}}) {
    const int most = gl::max_renderbuffer_samples(format);
    if (samples > most) {
      throw Error(names.samples + " " + std::to_string(samples) +
                  " exceeds this driver's largest sample count for " + format_name + " = " +
                  std::to_string(most));
    }
  }
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    // Checked first, before resolve_colour_ makes a texture of that size.
    : width_((require_target_fits(width, height, std::max(samples, 1)), width)),
      height_(height),
      samples_(std::max(samples, 1)),
      resolve_colour_(colour_desc(width, height)) {
  if (samples_ > 1) {
    glNamedRenderbufferStorageMultisample(multisample_colour_.id(), samples_, GL_RGBA8, width, height);
    glNamedFramebufferRenderbuffer(draw_framebuffer_.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                   multisample_colour_.id());
    draw_framebuffer_.attach_depth_renderbuffer(width, height, samples_);
  } else {
    draw_colour_ = std::make_unique<gl::Texture>(colour_desc(width, height));
    draw_framebuffer_.attach_color(*draw_colour_);
    draw_framebuffer_.attach_depth_renderbuffer(width, height, 0);
  }
  draw_framebuffer_.check_complete();
  resolve_framebuffer_.attach_color(resolve_colour_);
  resolve_framebuffer_.check_complete();
}

void OffscreenTarget::bind() const {
  draw_framebuffer_.bind();
  glViewport(0, 0, width_, height_);
}

ImageRgba8 OffscreenTarget::read_pixels() const {
  glBlitNamedFramebuffer(draw_framebuffer_.id(), resolve_framebuffer_.id(), 0, 0, width_, height_, 0, 0,
                         width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  ImageRgba8 image;
  image.width = width_;
  image.height = height_;
  image.pixels.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(resolve_colour_.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    static_cast<GLsizei>(image.pixels.size()), image.pixels.data());
  gl::check_errors("reading the offscreen image");
  flip_rows(image);
  return image;
}

ImageRgba8 read_framebuffer(int width, int height) {
  return read_framebuffer(0, 0, width, height);
}

ImageRgba8 read_framebuffer(int x, int y, int width, int height) {
  ImageRgba8 image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  flip_rows(image);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;  // screenshots are opaque
  return image;
}

}  // namespace relief::render
