// Ground colours by height and slope, shared by the window terrain and the tiled surfaces.
#include "horizon.glsl"
// Programs including it define RELIEF_WIREFRAME (1: the lines of the mesh in one dark colour, no shading):
// a compile-time switch, not a uniform, because llvmpipe pays for both sides of a branch on a uniform.


// Display colours; with the atmosphere the bands blend their linear values (folded at compile time).
#if RELIEF_ATMOSPHERE
#define RELIEF_GROUND_COLOUR(r, g, b) pow(vec3(r, g, b), vec3(2.2))
#else
#define RELIEF_GROUND_COLOUR(r, g, b) vec3(r, g, b)
#endif
const vec3 sand = RELIEF_GROUND_COLOUR(0.76, 0.70, 0.50);
const vec3 grass = RELIEF_GROUND_COLOUR(0.24, 0.42, 0.15);
const vec3 forest = RELIEF_GROUND_COLOUR(0.13, 0.28, 0.10);
const vec3 rock = RELIEF_GROUND_COLOUR(0.42, 0.38, 0.34);
const vec3 snow = RELIEF_GROUND_COLOUR(0.94, 0.95, 0.98);
const vec3 seabed = RELIEF_GROUND_COLOUR(0.50, 0.46, 0.34);

// smoothstep that stays defined when a preset makes the band empty or reversed (GLSL leaves
// smoothstep(a, b, x) undefined for a >= b).
float band(float low, float high, float x) {
  float width = max(high - low, 1e-3);
  float t = clamp((x - low) / width, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

vec3 ground_colour(float height, float slope_cos) {
  float h = height - frame.sea_level;
  vec3 colour = mix(seabed, sand, band(-20.0, 0.0, h));
  colour = mix(colour, grass, band(frame.beach_height * 0.6, frame.beach_height * 1.4, h));
  colour = mix(colour, forest, band(frame.beach_height * 3.0, frame.rock_height * 0.6, h) * 0.6);
  colour = mix(colour, rock, band(frame.rock_height * 0.85, frame.rock_height * 1.15, h));
  float steep = 1.0 - band(frame.rock_slope_cos - 0.06, frame.rock_slope_cos + 0.06, slope_cos);
  colour = mix(colour, rock, steep * band(0.0, frame.beach_height, h));
  float snow_cover = band(frame.snow_height * 0.92, frame.snow_height * 1.08, h) *
                     band(frame.rock_slope_cos - 0.15, frame.rock_slope_cos + 0.05, slope_cos);
  return mix(colour, snow, snow_cover);
}



// What a ground point's material depends on (ground_albedo).
struct GroundPoint {
  vec3 position;     // metres, in the frame the detail is fixed to (detail_position): the ground's own
  float height;      // metres, before the height scale (the sea at frame.sea_level)
  vec3 normal;       // the shading normal
  vec3 up;           // the outward vertical
  float exposure;    // the point's height over its neighbours' mean, over their spacing: > 0 ridges, < 0 hollows
  vec4 masks;        // the terrain pipeline's: sediment (m), wetness (0-1), scree (m), water depth (m)
  float footprint;   // metres a pixel spans there (detail finer than that is faded out)
};

#if RELIEF_MATERIALS
// Detail noise: value noise on a lattice of `cells` per detail period, so that a position taken modulo
// the period (FrameUniforms::detail_origin, in double on the CPU) gives the same detail far from the
// origin. A cheap integer hash of its own: the detail is shading, not terrain, and needs no CPU twin.
const float detail_period = RELIEF_GROUND_DETAIL_PERIOD;
float detail_lattice(ivec2 cell, int mask, uint salt) {
  uvec2 c = uvec2(cell & ivec2(mask));
  uint h = (c.x * 0x27d4eb2du) ^ (c.y * 0x165667b1u) ^ salt;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  return float(h >> 8) * (2.0 / 16777216.0) - 1.0;
}
float detail_value(vec2 p, int mask, uint salt) {
  vec2 i = floor(p);
  vec2 f = p - i;
  f = f * f * (3.0 - 2.0 * f);
  ivec2 c = ivec2(i);
  float a = detail_lattice(c, mask, salt), b = detail_lattice(c + ivec2(1, 0), mask, salt);
  float d = detail_lattice(c + ivec2(0, 1), mask, salt), e = detail_lattice(c + ivec2(1, 1), mask, salt);
  return mix(mix(a, b, f.x), mix(d, e, f.x), f.y);
}
// Octaves `first` to `last` of wavelength 1024 m down to 1 m (a factor of 4 apart), each faded out as it
// shrinks below two pixels, so the far ground neither shimmers nor turns flat. Octaves 0 and 1 (1024
// and 256 m) are the coarse detail: patches of vegetation and rock colour; 2 to 5 the fine: grain,
// tufts, stones. The loop ends at the first octave a pixel cannot show.
float detail_octaves(vec2 p, float footprint, uint salt, int first, int last) {
  float sum = 0.0;
  float wavelength = 1024.0 / float(1 << (2 * first));
  for (int k = first; k <= last; ++k) {
    float fade = clamp(wavelength / (2.0 * footprint) - 1.0, 0.0, 1.0);
    if (fade <= 0.0) break;
    int cells = int(detail_period / wavelength);
    // The metre-scale octaves as strong as the 16 m one: near the eye they are the ground's texture.
    float weight = k == 0 ? 0.65 : k == 1 ? 0.35 : k == 2 ? 0.4 : 0.3;
    sum += detail_value(p / wavelength, cells - 1, salt + uint(k) * 0x9e3779b9u) * fade * weight;
    wavelength *= 0.25;
  }
  return sum;
}
// Triplanar: the octaves on the three axis planes through the point, weighted by how squarely
// `facing` meets each (the fourth power of its components), so steep faces show the detail
// unstretched; planes of little weight are left out.
float triplanar_octaves(vec3 p, vec3 facing, float footprint, int first, int last) {
  vec3 w = pow(abs(facing), vec3(4.0));
  w /= w.x + w.y + w.z;
  float sum = 0.0;
  if (w.y > 0.02) sum += w.y * detail_octaves(p.xz, footprint, 0x1b873593u, first, last);
  if (w.x > 0.02) sum += w.x * detail_octaves(p.zy, footprint, 0xcc9e2d51u, first, last);
  if (w.z > 0.02) sum += w.z * detail_octaves(p.xy, footprint, 0xe6546b64u, first, last);
  return sum;
}
// .x the coarse detail, .y the fine. The octaves down to 16 m lie on the ground's plane in the flat
// worlds (colour patches and mottling, seen from afar; triplanar by the vertical on the sphere); only
// the two finest (4 m and 1 m), which show where a pixel is under 2 m, are triplanar by the normal.
// Afar, the triplanar loops end at their first octave, so the overview pays for one plane.
vec2 ground_detail(vec3 p, vec3 normal, vec3 up, float footprint) {
#if defined(RELIEF_SURFACE) && RELIEF_SURFACE == RELIEF_SURFACE_SPHERE
  float coarse = triplanar_octaves(p, up, footprint, 0, 1);
  float mid = triplanar_octaves(p, up, footprint, 2, 3);
#else
  float coarse = detail_octaves(p.xz, footprint, 0x1b873593u, 0, 1);
  float mid = detail_octaves(p.xz, footprint, 0x85ebca6bu, 2, 3);
#endif
  return vec2(coarse, mid + triplanar_octaves(p, normal, footprint, 4, 5));
}

const vec3 grass_dry = RELIEF_GROUND_COLOUR(0.45, 0.46, 0.24);
const vec3 rock_dark = RELIEF_GROUND_COLOUR(0.29, 0.27, 0.25);
const vec3 rock_warm = RELIEF_GROUND_COLOUR(0.54, 0.46, 0.38);
const vec3 silt = RELIEF_GROUND_COLOUR(0.55, 0.48, 0.36);
const vec3 scree = RELIEF_GROUND_COLOUR(0.56, 0.55, 0.53);
#endif

// The ground's albedo at a point. With RELIEF_MATERIALS the bands of ground_colour become materials
// chosen by altitude (lines broken by noise), slope, exposure and the pipeline's masks, with detail
// noise at every distance: rock in strata and grain on steep and convex ground, vegetation in patches
// and sediment in hollows, scree where the thermal stage shed it, wet ground darker, snow that settles
// on flat high ground and blows off ridges. Without, the bands as they were.
vec3 ground_albedo(GroundPoint g) {
  float slope_cos = dot(g.normal, g.up);
#if !RELIEF_MATERIALS
  return ground_colour(g.height, slope_cos);
#else
  vec2 detail = ground_detail(g.position, g.normal, g.up, g.footprint);
  float h = g.height - frame.sea_level;
  float ridge = clamp(g.exposure * 2.0, -1.0, 1.0);
  // Band lines wander by tens of metres, so no contour line shows.
  float wander = detail.x * frame.rock_height * 0.25;
  // Sand and seabed mottled by the fine detail (ripples, pebbles, wet patches).
  vec3 soil = mix(seabed, sand, band(-20.0, 0.0, h)) * (1.0 + detail.y * 0.4 + detail.x * 0.15);
  // Vegetation in patches: drier on ridges and where the coarse detail says so, woods in hollows.
  vec3 vegetation = mix(grass, grass_dry, clamp(0.25 + detail.x * 0.8 + ridge * 0.25, 0.0, 0.7));
  vegetation = mix(vegetation, forest, clamp(0.45 - detail.x * 1.5 - ridge * 0.5, 0.0, 1.0) * 0.8 *
                                          band(frame.beach_height * 3.0, frame.rock_height * 0.6, h + wander));
  vegetation *= 1.0 + detail.y * 0.6;
  vec3 colour = mix(soil, vegetation, band(frame.beach_height * 0.6, frame.beach_height * 1.4, h + detail.y * 2.0));
  // Rock: strata by height (about 7 m apart, faded out where a pixel spans them), bent by the coarse
  // detail; grain from the fine.
  float strata = (sin((g.height + detail.x * 30.0) * 0.9) * 0.5 + 0.5) * clamp(7.0 / (3.0 * g.footprint) - 1.0, 0.0, 1.0);
  vec3 stone = mix(rock, rock_warm, clamp(detail.x + 0.5, 0.0, 1.0));
  stone = mix(stone, rock_dark, strata * 0.35) * (1.0 + detail.y * 0.6);
  float steep = 1.0 - band(frame.rock_slope_cos - 0.08, frame.rock_slope_cos + 0.08, slope_cos - ridge * 0.05 + detail.y * 0.05);
  float bare = max(band(frame.rock_height * 0.85, frame.rock_height * 1.15, h + wander + ridge * 15.0),
                   steep * band(0.0, frame.beach_height, h));
  colour = mix(colour, stone, bare);
  // The pipeline's masks: fresh sediment, scree and wet ground.
  // Sediment a metre or two deep and scree a few decimetres deep cover the ground beneath.
  colour = mix(colour, silt * (1.0 + detail.y * 0.2), 1.0 - exp(-g.masks.x / 1.5));
  colour = mix(colour, scree * (1.0 + detail.y * 0.6), 1.0 - exp(-g.masks.z / 0.3));
  colour *= 1.0 - 0.45 * clamp(g.masks.y, 0.0, 1.0);
  // Snow settles where the ground is flat enough to hold it, deeper in hollows; wind strips ridges.
  float hold = band(frame.rock_slope_cos - 0.1, frame.rock_slope_cos + 0.12, slope_cos + detail.y * 0.08 - ridge * 0.1);
  float cover = band(frame.snow_height * 0.9, frame.snow_height * 1.1, h + wander * 0.6 - ridge * 30.0) * hold;
  return mix(colour, snow * (1.0 + detail.y * 0.04), cover);
#endif
}

// Lambert diffuse from the sun plus the sky's light, each scaled by how much of it reaches the point
// (horizon.glsl: shadows and ambient occlusion); `albedo` of ground_colour (linear with the
// atmosphere), `sun` the sun's light at the point (Air.sun). With the atmosphere `ambient` scales the
// sky's light (0.22, the default, as it is); without, it is the sky's share of the light.
vec3 lit_ground(vec3 albedo, vec3 normal, vec3 sun, SurfaceLight light, out float diffuse) {
  diffuse = max(dot(normal, frame.sun_direction), 0.0) * light.sun;
#if RELIEF_ATMOSPHERE
  return albedo / 3.14159265 * (sun * diffuse + sky_light() * light.sky * (frame.ambient / 0.22));
#else
  return albedo * (sun * diffuse * (1.0 - frame.ambient) + sky_light() * frame.ambient * light.sky);
#endif
}

// Blue (level 1) through green to red (the maximum), lit like the ground.
vec3 level_colour(float level, float max_level, float diffuse) {
  float t = clamp(log2(level) / log2(max(max_level, 2.0)), 0.0, 1.0);
  vec3 colour = t < 0.5 ? mix(vec3(0.1, 0.2, 1.0), vec3(0.1, 0.9, 0.2), t * 2.0)
                        : mix(vec3(0.1, 0.9, 0.2), vec3(1.0, 0.15, 0.1), t * 2.0 - 1.0);
  return colour * (0.35 + 0.65 * diffuse);
}
