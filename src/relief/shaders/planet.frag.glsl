#version 450 core
// The planet's surface: normals from neighbouring samples on the sphere, ground colours by height and
// slope, polar ice by latitude, the ocean below sea level, and the atmosphere's blue towards the limb.
#include "terrain_common.glsl"
#include "ground.glsl"
#include "planet_common.glsl"
in vec3 v_relative;
in vec2 v_uv;
flat in int v_face;
out vec4 out_colour;

vec3 surface(int face, vec2 uv) {
  vec3 direction = relief_cube_to_sphere(relief_cube_point(face, uv));
  return direction * (u_radius + face_height(face, uv) * u_planet_height_scale);  // centre-relative
}

void main() {
  float step = 2.0 / float(textureSize(u_faces, 0).x - 1);
  vec2 du = vec2(step, 0.0), dv = vec2(0.0, step);
  vec3 up = relief_cube_to_sphere(relief_cube_point(v_face, v_uv));
  vec3 normal = normalize(cross(surface(v_face, v_uv + du) - surface(v_face, v_uv - du),
                                surface(v_face, v_uv + dv) - surface(v_face, v_uv - dv)));
  if (dot(normal, up) < 0.0) normal = -normal;
  float ground = face_height(v_face, v_uv);
  vec3 view = normalize(-v_relative);
  vec3 colour;
  float diffuse;
  if (u_planet_water && ground < u_planet_sea_level) {
    float depth = u_planet_sea_level - ground;
    vec3 body = mix(vec3(0.10, 0.42, 0.46), vec3(0.02, 0.10, 0.22), 1.0 - exp(-depth / 300.0));
    diffuse = max(dot(up, u_sun_direction), 0.0);
    float fresnel = 0.02 + 0.98 * pow(1.0 - max(dot(view, up), 0.0), 5.0);
    colour = mix(body * (0.05 + 0.95 * diffuse), sky_horizon * diffuse, fresnel * 0.5);
  } else {
    vec3 albedo = ground_colour(ground, dot(normal, up));
    float latitude = abs(asin(clamp(up.y, -1.0, 1.0)));
    albedo = mix(albedo, snow, band(1.15, 1.25, latitude + ground / 20000.0));  // polar ice, lower on high ground
    // Night side: little ambient light from a sky that is not lit.
    colour = lit_ground(albedo, normal, diffuse) * (0.15 + 0.85 * smoothstep(-0.1, 0.2, dot(up, u_sun_direction)));
  }
  // The atmosphere: its scattering blue, thicker towards the limb and on the sunlit side.
  float rim = pow(1.0 - max(dot(view, up), 0.0), 3.0);
  float lit_air = smoothstep(-0.2, 0.3, dot(up, u_sun_direction));
  colour = mix(colour, vec3(0.35, 0.55, 1.0) * lit_air, clamp(rim * 0.8 + 0.08, 0.0, 1.0) * lit_air);
  out_colour = vec4(colour, 1.0);
}
