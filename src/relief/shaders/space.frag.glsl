#version 450 core
// Behind the planet: black space, and the thin glow of the atmosphere around the limb (the light
// scattered along the ray, approximated by how close the ray passes above the surface).
#include "lighting.glsl"
uniform vec3 u_centre;   // the planet's centre, metres from the eye
uniform float u_radius;
uniform float u_atmosphere;  // scale height of the glow, metres
in vec2 v_ndc;
out vec4 out_colour;

void main() {
  vec4 far_point = frame.inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
  vec3 ray = normalize(far_point.xyz / far_point.w);
  float along = dot(u_centre, ray);
  vec3 closest = ray * max(along, 0.0) - u_centre;  // from the centre to the ray's closest point
  float altitude = length(closest) - u_radius;
  float glow = along > 0.0 ? exp(-max(altitude, 0.0) / u_atmosphere) : 0.0;
  float lit = smoothstep(-0.3, 0.4, dot(normalize(closest), frame.sun_direction));
  vec3 space = vec3(0.30, 0.50, 1.0) * glow * lit;
  // Inside the atmosphere the sky is the flat terrain's gradient about the local vertical, fading into
  // space with height.
  vec3 up = normalize(-u_centre);
  float eye_altitude = length(u_centre) - u_radius;
  float inside = clamp(1.0 - eye_altitude / (8.0 * u_atmosphere), 0.0, 1.0);
  float elevation = clamp(dot(ray, up), 0.0, 1.0);
  vec3 sky = mix(sky_horizon, sky_zenith, pow(elevation, 0.6)) * smoothstep(-0.3, 0.3, dot(up, frame.sun_direction));
  out_colour = vec4(mix(space, sky, inside), 1.0);
}
