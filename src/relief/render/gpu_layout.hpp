#pragma once

// The binding slots, std430 records and the frame's uniform block that the shaders declare, included
// from the very files the shaders include (src/relief/shaders/bindings.glsl, frame_block.glsl), so the
// two languages cannot drift apart; the asserts below check that C++ lays them out as std430/std140 do.
#include <cstddef>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace relief::render::gpu {

using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;

#include "relief/shaders/bindings.glsl"
#include "relief/shaders/frame_block.glsl"

static_assert(sizeof(SurfaceTile) == 48 && offsetof(SurfaceTile, face) == 32);
static_assert(offsetof(FrameUniforms, inverse_view_projection) == 64);
static_assert(offsetof(FrameUniforms, frustum) == 128);
static_assert(offsetof(FrameUniforms, eye) == 224 && offsetof(FrameUniforms, fog_density) == 236);
static_assert(offsetof(FrameUniforms, sun_direction) == 240 && offsetof(FrameUniforms, ambient) == 252);
static_assert(offsetof(FrameUniforms, sea_level) == 256 && offsetof(FrameUniforms, eye_height) == 268);
static_assert(offsetof(FrameUniforms, beach_height) == 272 && offsetof(FrameUniforms, rock_slope_cos) == 284);
static_assert(offsetof(FrameUniforms, pixels_per_radian) == 288);
static_assert(offsetof(FrameUniforms, planet_centre) == 304 && offsetof(FrameUniforms, bottom_radius) == 316);
static_assert(offsetof(FrameUniforms, exposure) == 332 && offsetof(FrameUniforms, viewport_px) == 336);
static_assert(offsetof(FrameUniforms, detail_origin) == 352 && sizeof(FrameUniforms) == 368);

}  // namespace relief::render::gpu
