// Tessellation control shaders: the air (lighting.glsl) at each corner of the patch, worked out by that
// corner's invocation, for the evaluation shader to interpolate (air_patch_in.glsl): four evaluations a
// patch instead of one a tessellated vertex.
out vec3 tc_air_transmittance[];
out vec3 tc_air_in_scattered[];
out vec3 tc_air_sun[];

void pass_corner_air(vec3 to_point) {
  Air air = surface_air(to_point);
  tc_air_transmittance[gl_InvocationID] = air.transmittance;
  tc_air_in_scattered[gl_InvocationID] = air.in_scattered;
  tc_air_sun[gl_InvocationID] = air.sun;
}
