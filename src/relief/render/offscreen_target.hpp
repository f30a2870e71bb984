#pragma once

#include <memory>
#include <string>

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

// What a caller calls the target's width, height and sample count in messages ("--width").
struct TargetNames {
  std::string width = "width";
  std::string height = "height";
  std::string samples = "samples";
};
// Checks the size and sample count against [1, 16384] and the current driver's limits, before anything is
// drawn; throws relief::Error naming the value and the limit ("--samples 8 exceeds this driver's largest
// sample count for GL_DEPTH_COMPONENT24 = 4").
void require_target_fits(int width, int height, int samples, const TargetNames& names = {});

// Reads the currently bound framebuffer's colour (the window's back buffer, say), rows top to bottom.
ImageRgba8 read_framebuffer(int width, int height);
// The same of the rectangle whose lower left corner is (x, y) in GL's window coordinates.
ImageRgba8 read_framebuffer(int x, int y, int width, int height);

}  // namespace relief::render
