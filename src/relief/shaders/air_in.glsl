// The air of air_out.glsl, interpolated between the vertices.
in vec3 v_air_transmittance;
in vec3 v_air_in_scattered;
in vec3 v_air_sun;

Air vertex_air() { return Air(v_air_transmittance, v_air_in_scattered, v_air_sun); }
