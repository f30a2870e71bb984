// The shaping and blending of one terrain layer: the GLSL twin of noise::apply_shape and
// noise::blend_layer (src/relief/noise/layered_terrain.cpp), same operations in the same order.
// Which steps run and how the layer blends are compile-time choices (render::layer_defines): llvmpipe
// pays for every side of a branch on a uniform, so a plain layer would pay for terracing, the power
// curve and the texture fetches of blending it does not use. The values stay uniforms.
#ifndef RELIEF_SHAPE_ABSOLUTE
#define RELIEF_SHAPE_ABSOLUTE 0
#endif
#ifndef RELIEF_SHAPE_INVERT
#define RELIEF_SHAPE_INVERT 0
#endif
#ifndef RELIEF_SHAPE_POWER  // 1: a power other than 1 on a layer of non-zero amplitude
#define RELIEF_SHAPE_POWER 0
#endif
#ifndef RELIEF_TERRACE  // 1: terrace steps above 0 m
#define RELIEF_TERRACE 0
#endif
#ifndef RELIEF_SHAPE_CLAMP  // 1: a low or high bound is set
#define RELIEF_SHAPE_CLAMP 0
#endif
#ifndef RELIEF_BLEND  // -1: the value itself (first layer, mask pass); else noise::LayerBlend
#define RELIEF_BLEND -1
#endif

uniform float u_shape_power;
uniform float u_shape_reference;  // |amplitude| of the layer's noise
uniform float u_terrace_step;     // metres
uniform float u_terrace_sharpness;
uniform float u_shape_scale;
uniform float u_shape_offset;
uniform vec2 u_shape_clamp;  // low, high; the largest float where a side is unbounded

float relief_shape(float value) {
  float v = value;
#if RELIEF_SHAPE_ABSOLUTE
  v = abs(v);
#endif
#if RELIEF_SHAPE_INVERT
  v = -v;
#endif
#if RELIEF_SHAPE_POWER
  float curved = u_shape_reference * pow(abs(v) / u_shape_reference, u_shape_power);
  v = v < 0.0 ? -curved : curved;
#endif
#if RELIEF_TERRACE
  float t = v / u_terrace_step;
  float k = floor(t);
  float s = u_terrace_sharpness;
  float f = clamp((t - k - s) / (1.0 - s), 0.0, 1.0);
  v = u_terrace_step * (k + f * f * (3.0 - 2.0 * f));
#endif
  v = v * u_shape_scale + u_shape_offset;
#if RELIEF_SHAPE_CLAMP
  v = clamp(v, u_shape_clamp.x, u_shape_clamp.y);
#endif
  return v;
}

float relief_blend(float below, float layer, float mask) {
#if RELIEF_BLEND == 1
  return below * layer;
#elif RELIEF_BLEND == 2
  return max(below, layer);
#elif RELIEF_BLEND == 3
  return min(below, layer);
#elif RELIEF_BLEND == 4
  return below + clamp(mask, 0.0, 1.0) * (layer - below);
#else
  return below + layer;
#endif
}
