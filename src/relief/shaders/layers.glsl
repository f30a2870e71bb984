// The shaping and blending of one terrain layer: the GLSL twin of noise::apply_shape and
// noise::blend_layer (src/relief/noise/layered_terrain.cpp), same operations in the same order.
// Uniform-driven: the noise of each layer is a specialised program (noise.glsl), the arithmetic here
// costs a few instructions and would only multiply the programs if it were compiled in.

uniform bool u_shape_absolute;
uniform bool u_shape_invert;
uniform float u_shape_power;
uniform float u_shape_reference;  // |amplitude| of the layer's noise
uniform float u_terrace_step;     // metres; 0: none
uniform float u_terrace_sharpness;
uniform float u_shape_scale;
uniform float u_shape_offset;
uniform vec2 u_shape_clamp;  // low, high; the largest float where a side is unbounded
uniform int u_blend;         // -1: the value itself (first layer, mask pass); else noise::LayerBlend

float relief_shape(float value) {
  float v = value;
  if (u_shape_absolute) v = abs(v);
  if (u_shape_invert) v = -v;
  if (u_shape_power != 1.0 && u_shape_reference > 0.0) {
    float curved = u_shape_reference * pow(abs(v) / u_shape_reference, u_shape_power);
    v = v < 0.0 ? -curved : curved;
  }
  if (u_terrace_step > 0.0) {
    float t = v / u_terrace_step;
    float k = floor(t);
    float s = u_terrace_sharpness;
    float f = clamp((t - k - s) / (1.0 - s), 0.0, 1.0);
    v = u_terrace_step * (k + f * f * (3.0 - 2.0 * f));
  }
  v = v * u_shape_scale + u_shape_offset;
  return clamp(v, u_shape_clamp.x, u_shape_clamp.y);
}

float relief_blend(float below, float layer, float mask) {
  if (u_blend == 1) return below * layer;
  if (u_blend == 2) return max(below, layer);
  if (u_blend == 3) return min(below, layer);
  if (u_blend == 4) return below + clamp(mask, 0.0, 1.0) * (layer - below);
  return below + layer;
}
