// Tessellation evaluation shaders: the corners' air of air_patch_out.glsl, bilinear at the vertex
// (corners 0 (0, 0), 1 (1, 0), 2 (1, 1), 3 (0, 1)), handed on to the fragments (air_out.glsl).
in vec3 tc_air_transmittance[];
in vec3 tc_air_in_scattered[];
in vec3 tc_air_sun[];

void pass_patch_air(vec2 t) {
  pass_air_value(Air(mix(mix(tc_air_transmittance[0], tc_air_transmittance[1], t.x), mix(tc_air_transmittance[3], tc_air_transmittance[2], t.x), t.y),
                     mix(mix(tc_air_in_scattered[0], tc_air_in_scattered[1], t.x), mix(tc_air_in_scattered[3], tc_air_in_scattered[2], t.x), t.y),
                     mix(mix(tc_air_sun[0], tc_air_sun[1], t.x), mix(tc_air_sun[3], tc_air_sun[2], t.x), t.y)));
}
