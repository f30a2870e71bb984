#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "relief/noise/fbm.hpp"

namespace relief::noise {

// How a layer meets the layers before it (`below`, metres): add, multiply, max, min, or mask, which
// blends from below to the layer by a factor in [0, 1] made by the layer's own mask noise. The order is
// the GLSL RELIEF_BLEND number (layers.glsl): append only.
enum class LayerBlend { add, multiply, max, min, mask };

std::string_view to_string(LayerBlend blend);
LayerBlend parse_layer_blend(std::string_view name);  // throws relief::Error naming the value

// Shaping of one layer's noise value v, in this order:
//   absolute: v = |v|;  invert: v = -v;
//   power: v = sign(v) A (|v| / A)^power, with A = |amplitude| of the layer's noise (so the curve bends
//          the layer's own range and leaves its extremes where they were);
//   terrace: steps of terrace_step metres, v = step (k + smoothstep((f - s) / (1 - s))) with k + f = v / step
//            and s = terrace_sharpness: 0 rounds the steps off, towards 1 the risers turn vertical; the
//            curve stays continuous, so rounding differences move a height only slightly;
//   then v = v * scale + offset, then clamp to [clamp_low, clamp_high] where given.
struct LayerShape {
  bool absolute = false;
  bool invert = false;
  float power = 1.0f;
  float terrace_step = 0.0f;  // metres; 0: no terraces
  float terrace_sharpness = 0.5f;
  float scale = 1.0f;
  float offset = 0.0f;
  std::optional<float> clamp_low;
  std::optional<float> clamp_high;

  bool operator==(const LayerShape&) const = default;
};

struct LayerShapeLimits {
  static constexpr float min_power = 0.05f;
  static constexpr float max_power = 16.0f;
  static constexpr float max_terrace_step = 1e5f;
  static constexpr float max_terrace_sharpness = 0.99f;
  static constexpr float max_abs_scale = 1e3f;
  static constexpr float max_abs_offset = 1e5f;
};

struct TerrainLayer {
  FbmParams noise;
  LayerShape shape;
  LayerBlend blend = LayerBlend::add;  // ignored for the first layer, which sets the height
  // blend == mask: the factor is clamp(shape of the mask noise, 0, 1); e.g. amplitude 0.5, offset 0.5
  // for a mask that covers about half the ground.
  FbmParams mask_noise;
  LayerShape mask_shape;

  bool operator==(const TerrainLayer&) const = default;
};

// A terrain as an ordered list of layers; the height is the first layer's shaped value combined with each
// following layer in turn. A plain fBm is the one-layer terrain, and converts to it implicitly.
struct LayeredTerrain {
  static constexpr std::size_t max_layers = 8;
  std::vector<TerrainLayer> layers;

  LayeredTerrain() : layers(1) {}
  LayeredTerrain(const FbmParams& fbm) : layers{TerrainLayer{fbm, {}, LayerBlend::add, {}, {}}} {}  // NOLINT

  bool operator==(const LayeredTerrain&) const = default;
};

// Throws relief::Error naming the layer ("layer 2: ...") and the value out of range.
void validate(const LayerShape& shape);
void validate(const LayeredTerrain& terrain);

// The shaping and blending arithmetic, shared with nothing else so that the GLSL twin (layers.glsl)
// follows one definition.
float apply_shape(const LayerShape& shape, float amplitude, float value);
float blend_layer(LayerBlend blend, float below, float layer, float mask);

// The CPU reference of a layered terrain: heights on the ground plane and the 3D field.
class TerrainEvaluator {
 public:
  explicit TerrainEvaluator(const LayeredTerrain& terrain);
  // At a world point, anchored at the anchor-grid corner below it (Fbm::at).
  float at(double x, double z) const;
  float at(double x, double y, double z) const;
  // Each layer's (and mask's) octave anchors for one world anchor (fbm.hpp), for many points near it.
  struct Anchors {
    std::vector<NoiseAnchor> noise, mask;
  };
  Anchors anchor(double x, double z) const;
  Anchors anchor(double x, double y, double z) const;
  // At offset (dx, dz) / (dx, dy, dz) metres from the anchor.
  float at(const Anchors& anchors, float dx, float dz) const;
  float at(const Anchors& anchors, float dx, float dy, float dz) const;

 private:
  struct Layer {
    Fbm noise;
    std::optional<Fbm> mask;
    TerrainLayer description;
  };
  std::vector<Layer> layers_;
};

}  // namespace relief::noise
