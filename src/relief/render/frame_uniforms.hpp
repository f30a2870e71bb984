#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>

#include "relief/gl/objects.hpp"
#include "relief/io/preset.hpp"
#include "relief/render/gpu_layout.hpp"

namespace relief::render {

// What a frame's uniform block is made from.
struct FrameDesc {
  glm::mat4 view_projection{1.0f};
  glm::vec3 eye{0.0f};           // world position, or the origin for eye-relative surfaces
  float eye_height = 0.0f;       // eye-relative flat surfaces: the eye's height above zero
  ShadingSettings shading;       // sun, ambient, fog, bands, sea level and height scale
  float fog_distance = 4096.0f;  // metres per unit of fog density
  float fov_deg = 50.0f;
  float target_edge_px = 6.0f;
  float max_level = 64.0f;
  float viewport_height = 720.0f;  // pixels
  float viewport_width = 1280.0f;
  // The planet under the atmosphere: its radius and its centre from the eye; without, the flat
  // terrain's Earth-sized one straight below the eye (its height eye.y + eye_height).
  double planet_radius_m = 6360000.0;
  float air_distance = 20000.0f;  // metres the frame's air volume reaches: the far plane
  std::optional<glm::vec3> planet_centre;
  // Eye-relative surfaces: the eye's world position, whose remainder by the ground detail's period the
  // shaders add to relative positions (FrameUniforms::detail_origin). Absolute surfaces leave it at 0.
  glm::dvec3 world_eye{0.0};
};

// The frame block's contents: the frustum planes, the inverse projection, the sun's direction and the
// ground bands worked out once on the CPU.
gpu::FrameUniforms frame_uniforms(const FrameDesc& desc);

// The size of the viewport bound now, for FrameDesc::viewport_width and viewport_height.
glm::vec2 bound_viewport_size();

// The frame's uniform block on the GPU: set() writes it and binds it at RELIEF_BLOCK_FRAME, where every
// pass of the frame reads it (frame_block.glsl). Each renderer owns one and sets it at the start of its
// draw, so a pass never reads another renderer's frame.
class FrameBlock {
 public:
  FrameBlock();
  void set(const gpu::FrameUniforms& uniforms);
  void bind() const;
  const gpu::FrameUniforms& uniforms() const { return uniforms_; }

 private:
  gl::Buffer buffer_;
  gpu::FrameUniforms uniforms_{};
};

// The fixed-function state of a pass, as a value: apply() sets all of it, so no pass inherits what the
// one before left behind (a clear colour, blending, a polygon mode).
struct PipelineState {
  bool depth_test = true;
  bool depth_write = true;
  GLenum depth_func = GL_LEQUAL;
  bool cull_back_faces = false;
  bool blend = false;  // source alpha over
  bool wireframe = false;
  glm::vec4 clear_colour{0.0f, 0.0f, 0.0f, 0.0f};
};
void apply(const PipelineState& state);
// apply(state), then clears colour (to state.clear_colour) and depth.
void apply_and_clear(const PipelineState& state);

}  // namespace relief::render
