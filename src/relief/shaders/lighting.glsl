// The light of a frame, shared by every surface pass (terrain, tiles, water, sky, meshes): the sun's and
// the sky's light at a point, the sky's colour, aerial perspective and the output's encoding.
// RELIEF_ATMOSPHERE 1: the physically based atmosphere of atmosphere.glsl, radiance in units of the
// sun's irradiance, tone mapped (an ACES fit) and encoded as sRGB for the display. 0: the classic look,
// a gradient sky and exponential haze in display colours (no tone mapping).
#include "frame_block.glsl"
#if RELIEF_ATMOSPHERE
#include "atmosphere.glsl"
#endif

const vec3 sun_colour = vec3(1.0, 0.96, 0.88);
const vec3 sky_zenith = vec3(0.22, 0.42, 0.75);
const vec3 sky_horizon = vec3(0.70, 0.80, 0.92);

// A colour picked on screen (an albedo, a water tint) in the space the light works in: linear with the
// atmosphere, as it is without.
vec3 albedo_from_display(vec3 colour) {
#if RELIEF_ATMOSPHERE
  return pow(colour, vec3(2.2));
#else
  return colour;
#endif
}

// The sun's light reaching the point `to_point` (metres from the eye), before its cosine.
vec3 sun_light(vec3 to_point) {
#if RELIEF_ATMOSPHERE
  vec3 p = atmosphere_position(to_point);
  float r = length(p);
  return sun_irradiance(r, dot(p / r, frame.sun_direction));
#else
  return sun_colour;
#endif
}

// The sky's light on level ground, before ambient occlusion.
vec3 sky_light() {
#if RELIEF_ATMOSPHERE
  return sky_irradiance();
#else
  return mix(sky_horizon, sky_zenith, 0.5) * 1.6;
#endif
}

vec3 sky_colour(vec3 direction) {
#if RELIEF_ATMOSPHERE
  return sky_radiance(direction);
#else
  float up = clamp(direction.y, 0.0, 1.0);
  vec3 sky = mix(sky_horizon, sky_zenith, pow(up, 0.6));
  float sun = max(dot(direction, frame.sun_direction), 0.0);
  return sky + sun_colour * (pow(sun, 800.0) * 4.0 + pow(sun, 12.0) * 0.15);
#endif
}

// The air between the eye and a point `to_point` (the point minus the eye): what it lets through of the
// point's light, what it adds, and the sun's light reaching the point. Smooth over a surface, so the
// stage that places vertices works it out (air_out.glsl) and fragments interpolate it (air_in.glsl).
struct Air {
  vec3 transmittance;
  vec3 in_scattered;
  vec3 sun;  // the sun's light at the point, before its cosine
};

// With the atmosphere: the transmittance of the path, and as the light scattered in, the sky's radiance
// in that direction times the share of the whole ray's opacity that this part of it holds. Without: a
// haze of the horizon colour, warmer towards the sun.
Air air_at(vec3 to_point) {
  Air air;
#if RELIEF_ATMOSPHERE
  air.sun = sun_light(to_point);
  vec3 eye = -frame.planet_centre * 0.001;
  float r = length(eye);
  float d = length(to_point) * 0.001;
  vec3 direction = to_point / max(d * 1000.0, 1e-6);
  float mu = dot(direction, eye / r);
  air.transmittance = vec3(1.0);
  air.in_scattered = vec3(0.0);
  if (r > frame.top_radius) {  // from space: the air begins where the ray enters it
    float start = distance_to_sphere(r, mu, frame.top_radius, false);
    if (start < 0.0 || start >= d) return air;
    float r_start = sqrt(start * start + 2.0 * r * mu * start + r * r);
    mu = (r * mu + start) / r_start;
    r = r_start;
    d -= start;
  }
  air.transmittance = transmittance_between(r, mu, d);
  vec3 whole = ray_hits_ground(r, mu)
                   ? transmittance_between(r, mu, distance_to_sphere(r, mu, frame.bottom_radius, false))
                   : transmittance_to_top(r, mu);
  vec3 share = (vec3(1.0) - air.transmittance) / max(vec3(1.0) - whole, vec3(1e-4));
  air.in_scattered = sky_radiance(direction) * min(share, vec3(1.0));
#else
  air.sun = sun_colour;
  float distance = length(to_point);
  float fog = 1.0 - exp2(-1.442695 * distance / frame.fog_distance * frame.fog_density);
  float towards_sun = max(dot(to_point / max(distance, 1e-6), frame.sun_direction), 0.0);
  towards_sun *= towards_sun;
  towards_sun *= towards_sun;
  air.transmittance = vec3(1.0 - fog);
  air.in_scattered = (sky_horizon + sun_colour * (towards_sun * 0.25)) * fog;
#endif
  return air;
}

vec3 through_air(vec3 colour, Air air) { return colour * air.transmittance + air.in_scattered; }

const ivec3 air_volume_size = ivec3(32, 32, 32);

// RELIEF_AIR_VOLUME 1 (with the atmosphere): surfaces read their air from the frame's air volume. The
// planet leaves it 0: seen from orbit its ground lies in the last few of the volume's slices, far apart,
// where the air changes most; it works the air out at its (few, coarse) vertices instead.
#if RELIEF_ATMOSPHERE && RELIEF_AIR_VOLUME && !defined(RELIEF_AIR_VOLUME_PASS)
layout(binding = RELIEF_UNIT_AIR_TRANSMITTANCE) uniform sampler3D u_air_transmittance;
layout(binding = RELIEF_UNIT_AIR_IN_SCATTERED) uniform sampler3D u_air_in_scattered;
#endif

// The air at `to_point` as the stages that place vertices need it: with the atmosphere read from the
// frame's air volume (atmosphere_air.comp.glsl) where the point projects, the sunlight worked out (one
// table read); without, air_at (a few operations).
Air surface_air(vec3 to_point) {
#if RELIEF_ATMOSPHERE && RELIEF_AIR_VOLUME && !defined(RELIEF_AIR_VOLUME_PASS)
  vec4 clip = frame.view_projection * vec4(to_point + frame.eye, 1.0);
  vec2 screen = clip.w > 0.0 ? clamp(clip.xy / clip.w * 0.5 + 0.5, 0.0, 1.0) : vec2(0.5);
  float depth = sqrt(clamp(length(to_point) / frame.air_distance, 0.0, 1.0));
  // Texel centres hold (i + 0.5) / 32 of the slice, whose distance is that squared.
  vec3 uvw = vec3(screen, depth);
  Air air;
  air.transmittance = textureLod(u_air_transmittance, uvw, 0.0).rgb;
  air.in_scattered = textureLod(u_air_in_scattered, uvw, 0.0).rgb;
  air.sun = sun_light(to_point);
  return air;
#else
  return air_at(to_point);
#endif
}

// Water of tint `body` (a display colour) seen along `view` (unit, towards the eye) with surface normal
// `up`, under sunlight `sun`: its body lit by the sun and the sky, the sky's reflection over it by
// Schlick's Fresnel term.
vec3 water_surface(vec3 body, vec3 view, vec3 up, vec3 sun) {
  float fresnel = 0.02 + 0.98 * pow(1.0 - max(dot(view, up), 0.0), 5.0);
  vec3 reflected = sky_colour(reflect(-view, up));
  float sun_cos = max(dot(up, frame.sun_direction), 0.0);
#if RELIEF_ATMOSPHERE
  vec3 lit = albedo_from_display(body) / 3.14159265 * (sun * sun_cos + sky_light());
#else
  vec3 lit = body * (0.35 + 0.65 * sun_cos);
#endif
  return mix(lit, reflected, fresnel);
}

// The sun's disc seen along `direction` from the eye, where nothing hides it: its radiance (the
// irradiance spread over the disc's solid angle) dimmed by the air, with the atmosphere; a glow without.
vec3 sun_disc(vec3 direction) {
#if RELIEF_ATMOSPHERE
  float inside = smoothstep(cos(sun_angular_radius * 1.2), cos(sun_angular_radius * 0.8), dot(direction, frame.sun_direction));
  vec3 eye = -frame.planet_centre * 0.001;
  float r = length(eye);
  float mu = dot(direction, eye / r);
  if (inside <= 0.0 || ray_hits_ground(r, mu)) return vec3(0.0);
  return transmittance_to_top(r, mu) * inside / (pi * sun_angular_radius * sun_angular_radius);
#else
  return vec3(0.0);  // sky_colour's glow holds it
#endif
}

// What the background shows along `direction`: the sky, and below the horizon the planet's surface far
// away beyond the drawn terrain (a plain of albedo 0.3 lit by the sun and the sky, seen through the air),
// from the sky-view pass's background table; the sun's disc not included.
vec3 background_radiance(vec3 direction) {
#if RELIEF_ATMOSPHERE
  return sky_radiance_from(u_background_view, direction);
#else
  return sky_colour(direction);
#endif
}

// The pixel written for `colour`: with the atmosphere, exposed, tone mapped (Narkowicz's fit of the ACES
// curve) and encoded as sRGB; without, as it is.
vec4 display(vec3 colour, float alpha) {
#if RELIEF_ATMOSPHERE
  vec3 x = max(colour * frame.exposure, vec3(0.0));
  vec3 mapped = clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
  // The sRGB curve by Ian Taylor's fit of three square roots, within half a grey level of the exact
  // curve and several times cheaper than pow() on a software renderer.
  vec3 s1 = sqrt(mapped), s2 = sqrt(s1), s3 = sqrt(s2);
  vec3 srgb = clamp(0.662002687 * s1 + 0.684122060 * s2 - 0.323583601 * s3 - 0.0225411470 * mapped, 0.0, 1.0);
  return vec4(srgb, alpha);
#else
  return vec4(colour, alpha);
#endif
}
