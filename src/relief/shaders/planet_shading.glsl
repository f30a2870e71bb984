// The planet's colour at a surface point (surface.frag.glsl with RELIEF_SURFACE_SPHERE): `point` the
// ground there (ground.glsl), `to_point` the point minus the eye, `sun` the sunlight there (Air.sun),
// `light` what reaches it of the sun and sky (horizon.glsl).
// RELIEF_WATER 1: below the planet's sea level is water.
uniform float u_planet_rim;  // 1 from space, fading to 0 near the ground, where the limb is the horizon
vec3 planet_colour(GroundPoint point, vec3 to_point, vec3 sun, SurfaceLight light) {
  vec3 normal = point.normal, up = point.up;
  float ground = point.height;
  vec3 colour;
  float diffuse;
  vec3 view = normalize(-to_point);
#if RELIEF_WATER
  if (ground < frame.sea_level) {
    float depth = frame.sea_level - ground;
    vec3 body = mix(vec3(0.10, 0.42, 0.46), vec3(0.02, 0.10, 0.22), 1.0 - exp(-depth / 300.0));
    colour = water_surface(body, view, up, sun);
  } else
#endif
  {
    vec3 albedo = ground_albedo(point);
    float latitude = abs(asin(clamp(up.y, -1.0, 1.0)));
    albedo = mix(albedo, snow, band(1.15, 1.25, latitude + ground / 20000.0));  // polar ice, lower on high ground
    // Night side: little ambient light from a sky that is not lit (the sky's light is the eye's).
    colour = lit_ground(albedo, normal, sun, light, diffuse) * (0.15 + 0.85 * smoothstep(-0.1, 0.2, dot(up, frame.sun_direction)));
  }
#if !RELIEF_ATMOSPHERE
  // The atmosphere, faked: its scattering blue, thicker towards the limb and on the sunlit side.
  float rim = pow(1.0 - max(dot(view, up), 0.0), 3.0);
  float lit_air = smoothstep(-0.2, 0.3, dot(up, frame.sun_direction));
  colour = mix(colour, vec3(0.35, 0.55, 1.0) * lit_air, clamp(rim * 0.8 + 0.08, 0.0, 1.0) * lit_air * u_planet_rim);
#endif
  return colour;
}
