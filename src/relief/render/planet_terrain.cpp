#include "relief/render/planet_terrain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <numbers>
#include <string>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/terrain_renderer.hpp"
#include "relief/render/tessellation_lod.hpp"

namespace relief::render {

noise::LayeredTerrain default_planet_terrain() {
  noise::LayeredTerrain terrain;
  noise::FbmParams& continents = terrain.layers[0].noise;
  continents.basis = noise::Basis::simplex;  // no 256-cell period over a whole planet
  continents.frequency = 1.0f / 4.0e6f;
  continents.octaves = 9.0f;
  continents.gain = 0.55f;
  continents.amplitude = 3000.0f;
  continents.offset = -200.0f;
  continents.seed = 7;
  noise::TerrainLayer mountains;
  mountains.noise.basis = noise::Basis::simplex;
  mountains.noise.fractal = noise::Fractal::ridged;
  mountains.noise.frequency = 1.0f / 1.2e6f;
  mountains.noise.octaves = 8.0f;
  mountains.noise.amplitude = 1400.0f;
  mountains.noise.seed = 8;
  mountains.shape.power = 2.5f;
  // Ranges only on the continents: the mask is the continents' own noise, above the coast.
  mountains.blend = noise::LayerBlend::mask;
  mountains.mask_noise = continents;
  mountains.mask_noise.amplitude = 1.0f;
  mountains.mask_noise.offset = 0.0f;
  mountains.mask_shape.scale = 3.0f;
  terrain.layers.push_back(mountains);
  // Hills and valleys a walker sees: kilometres across, a few hundred metres high, with detail down to
  // about 6 m (12 octaves; float noise inputs near 1e6 cells still resolve an eighth of a cell, far
  // below the finest tiles' 1.9 m samples).
  noise::TerrainLayer hills;
  hills.noise.basis = noise::Basis::simplex;
  hills.noise.fractal = noise::Fractal::hybrid;
  hills.noise.frequency = 1.0f / 16000.0f;
  hills.noise.octaves = 13.0f;
  hills.noise.amplitude = 500.0f;
  hills.noise.seed = 9;
  hills.blend = noise::LayerBlend::add;
  terrain.layers.push_back(hills);
  return terrain;
}

void draw_planet_background(const gl::Program& program, const gl::VertexArray& empty_array,
                            const glm::vec3& centre, double radius) {
  program.set("u_centre", centre);
  program.set("u_radius", static_cast<float>(radius));
  program.set("u_atmosphere", static_cast<float>(radius * 0.012));  // the glow's scale height
  draw_background(program, empty_array);
}

double PlanetLayout::uv_size(int level) const {
  return std::ldexp(2.0, level - (levels - 1));
}

double PlanetLayout::metres(int level) const {
  return uv_size(level) * std::numbers::pi / 4.0 * radius;  // a face spans 90 degrees for 2 units of u
}

namespace {
glm::dvec3 tile_centre(const PlanetLayout& layout, const TileKey& key) {
  const double s = layout.uv_size(key.level);
  const noise::Direction d = noise::cube_to_sphere(
      noise::cube_point(static_cast<noise::CubeFace>(key.face), -1.0 + (static_cast<double>(key.x) + 0.5) * s,
                        -1.0 + (static_cast<double>(key.z) + 0.5) * s));
  return glm::dvec3(d.x, d.y, d.z) * layout.radius;
}
}  // namespace

std::vector<TileKey> select_planet_tiles(const PlanetLayout& layout, const glm::dvec3& eye) {
  std::vector<TileKey> leaves;
  std::function<void(const TileKey&)> visit = [&](const TileKey& key) {
    const double size = layout.metres(key.level);
    const double distance = std::max(glm::length(eye - tile_centre(layout, key)) - 0.75 * size, 1e-3);
    const double texel_px = size / (layout.tile_samples - 1) / distance * layout.pixels_per_radian;
    if (key.level == 0 || texel_px <= layout.texel_px) {
      leaves.push_back(key);
      return;
    }
    for (int k = 0; k < 4; ++k) visit({key.level - 1, key.x * 2 + (k & 1), key.z * 2 + (k >> 1), key.face});
  };
  for (int face = 0; face < 6; ++face) visit({layout.levels - 1, 0, 0, face});
  std::stable_sort(leaves.begin(), leaves.end(), [&](const TileKey& a, const TileKey& b) {
    return glm::length(eye - tile_centre(layout, a)) < glm::length(eye - tile_centre(layout, b));
  });
  return leaves;
}

std::vector<TileKey> SphereTilePolicy::wanted_tiles(const glm::dvec3& eye) const {
  return select_planet_tiles(layout_, eye);
}

void SphereTilePolicy::generate(HeightmapGenerator& generator, const TileKey& key, int tile_samples) {
  const double s = layout_.uv_size(key.level), spacing = s / (tile_samples - 1);
  generator.generate_planet_tile(planet_.terrain, planet_.radius, key.face,
                                 -1.0 + static_cast<double>(key.x) * s - spacing,
                                 -1.0 + static_cast<double>(key.z) * s - spacing, spacing, tile_samples + 2);
}

gpu::SurfaceTile SphereTilePolicy::record(const TileKey& key, const glm::dvec3& eye, int tile_samples) const {
  const double s = layout_.uv_size(key.level);
  const double u0 = -1.0 + static_cast<double>(key.x) * s, v0 = -1.0 + static_cast<double>(key.z) * s;
  const noise::Direction corner =
      noise::cube_to_sphere(noise::cube_point(static_cast<noise::CubeFace>(key.face), u0, v0));
  const glm::vec3 anchor(glm::dvec3(corner.x, corner.y, corner.z) * layout_.radius - eye);
  gpu::SurfaceTile tile{};
  tile.anchor_skirt =
      glm::vec4(anchor, static_cast<float>(8.0 * layout_.metres(key.level) / (tile_samples - 1)));
  tile.origin_size_layer =
      glm::vec4(static_cast<float>(u0), static_cast<float>(v0), static_cast<float>(s), 0.0f);
  tile.face = glm::ivec4(key.face, 0, 0, 0);
  return tile;
}

namespace {
PlanetLayout planet_layout(const noise::PlanetParams& planet, const PlanetTerrain::Settings& settings) {
  noise::validate(planet);
  PlanetLayout layout;
  layout.radius = planet.radius;
  layout.tile_samples = settings.tile_samples;
  // The finest tiles about 240 m across whatever the radius (at least one level).
  layout.levels = std::clamp(
      static_cast<int>(std::ceil(std::log2(planet.radius * std::numbers::pi / 2.0 / 240.0))) + 1, 1, 24);
  return layout;
}

}  // namespace

PlanetTerrain::PlanetTerrain(const gl::ShaderLibrary& library, const noise::PlanetParams& planet,
                             const Settings& settings)
    : planet_(planet),
      ground_(planet),
      settings_(settings),
      layout_(planet_layout(planet, settings)),
      surface_(library, surface_settings_of(settings), std::make_unique<SphereTilePolicy>(layout_, planet)),
      atmosphere_(library),
      space_program_(library, {{GL_VERTEX_SHADER, "sky.vert.glsl"}, {GL_FRAGMENT_SHADER, "space.frag.glsl"}}),
      sky_programs_(library, {{GL_VERTEX_SHADER, "sky.vert.glsl"}, {GL_FRAGMENT_SHADER, "sky.frag.glsl"}}) {}

void PlanetTerrain::set_planet(const noise::PlanetParams& planet) {
  if (planet == planet_) return;
  noise::validate(planet);
  if (planet.radius != planet_.radius)
    throw Error("PlanetTerrain::set_planet: the radius is fixed when it is made");
  planet_ = planet;
  ground_ = noise::PlanetEvaluator(planet);
  policy().set_planet(planet);
  surface_.clear();
  lowest_ground_.reset();
}

bool PlanetTerrain::reload_shaders() {
  const bool surface = surface_.reload_shaders();
  const bool space = space_program_.reload_if_changed();
  const bool sky = sky_programs_.reload_if_changed();
  const bool air = atmosphere_.reload_shaders();
  if (surface) lowest_ground_.reset();
  return surface || space || sky || air;
}

std::string PlanetTerrain::shader_error() const {
  if (std::string error = surface_.shader_error(); !error.empty()) return error;
  if (std::string error = space_program_.last_error(); !error.empty()) return error;
  if (std::string error = sky_programs_.last_error(); !error.empty()) return error;
  return atmosphere_.shader_error();
}

void PlanetTerrain::update(const glm::dvec3& eye, bool fill) {
  surface_.update(eye, fill);
  if (!lowest_ground_) find_lowest_ground();
}

void PlanetTerrain::find_lowest_ground() {
  float lowest = 3.4e38f, highest = -3.4e38f;
  for (int face = 0; face < 6; ++face) {
    const std::optional<glm::vec2> range = surface_.tile_range({layout_.levels - 1, 0, 0, face});
    if (!range) return;
    lowest = std::min(lowest, range->x);
    highest = std::max(highest, range->y);
  }
  lowest_ground_ = static_cast<double>(lowest) - static_cast<double>(highest - lowest);
}

double PlanetTerrain::occluder_radius(const ShadingSettings& shading) const {
  const auto scale = static_cast<double>(shading.height_scale);
  if (shading.water) return planet_.radius + static_cast<double>(shading.sea_level) * scale;
  if (!lowest_ground_) return 0.0;
  return std::max(planet_.radius + std::min(*lowest_ground_ * scale, 0.0) - 1.0, 0.0);
}

double PlanetTerrain::surface_height(const glm::dvec3& direction, const ShadingSettings& shading) const {
  const auto scale = static_cast<double>(shading.height_scale);
  const double ground = static_cast<double>(ground_.height({direction.x, direction.y, direction.z})) * scale;
  return shading.water ? std::max(ground, static_cast<double>(shading.sea_level) * scale) : ground;
}

void PlanetTerrain::draw(const Frame& frame) {
  Camera camera = frame.camera;
  camera.position = glm::vec3(0.0f);
  const double distance = glm::length(frame.eye);
  const double altitude = std::max(distance - planet_.radius, 0.5);
  // The near plane follows the height above the ground, not above the sphere: 2 m over a 400 m hill
  // must not clip the ground in front of the eye.
  const double above_ground =
      std::max(distance - planet_.radius - surface_height(frame.eye / distance, frame.shading), 0.5);
  camera.near_plane = static_cast<float>(std::clamp(above_ground * 0.05, 0.05, 1e6));
  camera.far_plane =
      static_cast<float>(std::sqrt(std::max(distance * distance - planet_.radius * planet_.radius, 0.0)) +
                         planet_.radius * 0.2 + altitude);
  // Near the ground "up" is the local vertical, not the world's +y (that would roll the horizon).
  const glm::vec3 local_up = glm::vec3(glm::normalize(frame.eye));
  const glm::vec3 forward = camera.forward();
  const bool near_ground = altitude < 0.5 * planet_.radius && std::abs(glm::dot(forward, local_up)) < 0.99f;
  const glm::vec3 view_up = frame.view_up ? *frame.view_up
                            : near_ground ? local_up
                                          : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0.0f), forward, view_up);
  FrameDesc desc = surface_.frame_desc(camera.projection(frame.aspect) * view, camera,
                                       planet_bands(frame.shading), settings_.target_edge_px);
  desc.fog_distance = static_cast<float>(std::max(altitude * 20.0, 4096.0));
  desc.planet_radius_m = planet_.radius;
  desc.planet_centre = glm::vec3(-frame.eye);
  desc.world_eye = frame.eye;
  frame_block_.set(frame_uniforms(desc));
  if (frame.shading.atmosphere) atmosphere_.prepare(frame_block_.uniforms(), false);

  PipelineState state;  // skirts are seen from both sides: no culling
  state.wireframe = frame.wireframe;
  apply_and_clear(state);
  TiledSurface::Draw draw = TiledSurface::lit_draw(frame.eye, frame.shading);
  draw.wireframe = frame.wireframe;
  draw.air_volume = false;
  draw.cull = frame.cull;
  draw.skirts = frame.skirts;
  draw.count_triangles = frame.count_triangles;
  const auto centre = glm::vec3(-frame.eye);
  const auto occluder = static_cast<float>(occluder_radius(frame.shading));
  const auto rim = static_cast<float>(std::clamp(altitude / (0.05 * planet_.radius), 0.0, 1.0));
  draw.set_uniforms = [&](const gl::Program& program) {
    program.set("u_radius", static_cast<float>(planet_.radius));
    program.set("u_centre", centre);
    program.set("u_occluder_radius", occluder);
    program.set("u_planet_rim", rim);
  };
  surface_.draw(draw);
  if (frame.background) {
    apply(PipelineState{});
    if (frame.shading.atmosphere) {
      draw_background(sky_programs_.get(air_defines(frame.shading)), empty_array_);
    } else {
      draw_planet_background(space_program_.program(), empty_array_, centre, planet_.radius);
    }
  }
  glBindVertexArray(0);
  gl::check_errors("planet tiles drawing");
}

PlanetTerrain::Frame planet_frame(const PlanetCamera& camera, float fov_deg) {
  PlanetTerrain::Frame frame;
  frame.eye = camera.eye();
  frame.camera = camera_looking_from(frame.eye, frame.eye + camera.forward() * 1000.0, fov_deg);
  frame.view_up = glm::vec3(camera.view_up());
  return frame;
}

ImageRgba8 render_planet_terrain_image(PlanetTerrain& planet, const PlanetTerrain::Frame& frame, int width,
                                       int height, int samples) {
  OffscreenTarget target(width, height, samples);
  gl::FramebufferScope restore;
  target.bind();
  PlanetTerrain::Frame sized = frame;
  sized.aspect = static_cast<float>(width) / static_cast<float>(height);
  planet.draw(sized);
  return target.read_pixels();
}

}  // namespace relief::render
