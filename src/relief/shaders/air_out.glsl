// The stage that places vertices hands the air between the eye and each vertex (lighting.glsl's Air) on
// to the fragments, which read it with air_in.glsl: worked out per vertex, since it changes slowly over
// a surface, where per fragment it took most of a frame on a software renderer.
out vec3 v_air_transmittance;
out vec3 v_air_in_scattered;
out vec3 v_air_sun;

void pass_air_value(Air air) {
  v_air_transmittance = air.transmittance;
  v_air_in_scattered = air.in_scattered;
  v_air_sun = air.sun;
}

void pass_air(vec3 to_point) { pass_air_value(surface_air(to_point)); }
