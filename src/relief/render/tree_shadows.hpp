#pragma once
// The shadows trees and boulders cast on the ground (tree_shadows.glsl): a depth map of the instances
// near the eye seen from the sun, made by Forest::render_shadows each frame a forest is drawn with
// shadows on, read by the window's and the endless terrain's ground.

#include <glm/mat4x4.hpp>
#include <string>

#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"

namespace relief::render {

struct TreeShadows {
  const gl::Texture* depth = nullptr;  // GL_DEPTH_COMPONENT32F with depth comparison; none: no shadows
  glm::mat4 matrix{1.0f};              // eye-relative position -> the map's [0, 1]^3
};

// RELIEF_TREE_SHADOWS for a ground program: 1 with a map, else 0.
std::string tree_shadow_defines(const TreeShadows* shadows);
// Binds the map and sets its matrix on a program built with tree_shadow_defines(shadows).
void set_tree_shadows(const gl::Program& program, const TreeShadows* shadows);

// The depth map itself: a square depth texture and its framebuffer (no colour).
class TreeShadowMap {
 public:
  explicit TreeShadowMap(int size = 1024);
  // Binds the framebuffer with the map's viewport and clears its depth to the far plane.
  void begin() const;
  const gl::Texture& depth() const { return depth_; }
  int size() const { return size_; }

 private:
  int size_;
  gl::Texture depth_;
  gl::Framebuffer framebuffer_;
};

}  // namespace relief::render
