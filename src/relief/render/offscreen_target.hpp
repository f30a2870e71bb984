#pragma once

#include <memory>

#include "relief/core/image.hpp"
#include "relief/gl/objects.hpp"

namespace relief::render {

// A colour + depth framebuffer for headless rendering and screenshots, multisampled when samples > 1
// and resolved into a single-sampled texture for reading.
class OffscreenTarget {
 public:
  OffscreenTarget(int width, int height, int samples = 4);

  void bind() const;  // binds the framebuffer and sets the viewport to its size
  // Resolves and returns the pixels, rows top to bottom.
  ImageRgba8 read_pixels() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  int samples_;
  gl::Framebuffer draw_framebuffer_;
  std::unique_ptr<gl::Texture> draw_colour_;  // single-sampled case
  gl::Object<gl::RenderbufferKind> multisample_colour_;
  gl::Framebuffer resolve_framebuffer_;
  gl::Texture resolve_colour_;
};

// Reads the currently bound framebuffer's colour (the window's back buffer, say), rows top to bottom.
ImageRgba8 read_framebuffer(int width, int height);

}  // namespace relief::render
