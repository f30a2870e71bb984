#include "relief/render/offscreen_target.hpp"

#include <algorithm>
#include <string>

#include "relief/core/error.hpp"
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

int checked_size(int value, const char* name) {
  if (value < 1 || value > max_target_size) {
    throw Error(std::string(name) + " " + std::to_string(value) + " is outside [1, " +
                std::to_string(max_target_size) + "]");
  }
  return value;
}
}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(checked_size(width, "width")),
      height_(checked_size(height, "height")),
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
  ImageRgba8 image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  flip_rows(image);
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;  // screenshots are opaque
  return image;
}

}  // namespace relief::render
