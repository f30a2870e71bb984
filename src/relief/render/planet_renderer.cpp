#include "relief/render/planet_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>
#include <optional>
#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/terrain_renderer.hpp"

namespace relief::render {

namespace {
gl::TextureDesc faces_desc(int size) {
  gl::TextureDesc desc;
  desc.internal_format = GL_R32F;
  desc.width = desc.height = size;
  desc.layers = 6;
  return desc;
}

std::vector<float> face_patches(int patches) {
  std::vector<float> corners;
  const float step = 2.0f / static_cast<float>(patches);
  for (int j = 0; j < patches; ++j)
    for (int i = 0; i < patches; ++i) {
      const float u0 = -1.0f + static_cast<float>(i) * step, v0 = -1.0f + static_cast<float>(j) * step;
      const float u1 = i + 1 == patches ? 1.0f : u0 + step, v1 = j + 1 == patches ? 1.0f : v0 + step;
      for (float value : {u0, v0, u1, v0, u1, v1, u0, v1}) corners.push_back(value);
    }
  return corners;
}
}  // namespace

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
  // Hills and valleys a walker sees: kilometres across, a few hundred metres high.
  noise::TerrainLayer hills;
  hills.noise.basis = noise::Basis::simplex;
  hills.noise.fractal = noise::Fractal::derivative;
  hills.noise.frequency = 1.0f / 12000.0f;
  hills.noise.octaves = 9.0f;
  hills.noise.amplitude = 220.0f;
  hills.noise.seed = 9;
  hills.blend = noise::LayerBlend::add;
  terrain.layers.push_back(hills);
  return terrain;
}

PlanetRenderer::PlanetRenderer(const gl::ShaderLibrary& library, int face_size, int patches_per_face)
    : generator_(library),
      face_size_(face_size),
      faces_(faces_desc(face_size)),
      program_(library, {{GL_VERTEX_SHADER, "planet.vert.glsl"},
                         {GL_TESS_CONTROL_SHADER, "planet.tesc.glsl"},
                         {GL_TESS_EVALUATION_SHADER, "planet.tese.glsl"},
                         {GL_FRAGMENT_SHADER, "planet.frag.glsl"}}),
      space_program_(library, {{GL_VERTEX_SHADER, "sky.vert.glsl"}, {GL_FRAGMENT_SHADER, "space.frag.glsl"}}),
      patch_vertices_(std::span<const float>(face_patches(patches_per_face))) {
  patch_vertex_count_ = static_cast<int>(patch_vertices_.size() / (2 * sizeof(float)));
  patch_array_.attach_vertices(0, patch_vertices_, 2 * sizeof(float));
  patch_array_.float_attribute(0, 0, 2, 0);
}

void PlanetRenderer::generate(const noise::PlanetParams& planet) {
  noise::validate(planet);
  for (int face = 0; face < 6; ++face) {
    generator_.generate_planet_face(planet.terrain, planet.radius, face, face_size_);
    glCopyImageSubData(generator_.texture().id(), GL_TEXTURE_2D, 0, 0, 0, 0, faces_.id(), GL_TEXTURE_2D_ARRAY,
                       0, 0, 0, face, face_size_, face_size_, 1);
  }
  radius_ = planet.radius;
  gl::check_errors("planet generation");
}

void PlanetRenderer::draw(const Frame& frame) {
  if (radius_ <= 0.0) throw Error("PlanetRenderer::draw before generate");
  Camera camera = frame.camera;
  camera.position = glm::vec3(0.0f);
  const double distance = glm::length(frame.eye);
  const double altitude = std::max(distance - radius_, 1.0);
  camera.near_plane = static_cast<float>(std::clamp(altitude * 0.3, 0.5, 1e6));
  camera.far_plane = static_cast<float>(distance + 2.0 * radius_);
  const glm::mat4 view_projection = camera.projection(frame.aspect) * camera.view();
  const glm::vec3 centre = glm::vec3(-frame.eye);

  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  const gl::Program& program = program_.program();
  program.set("u_view_projection", view_projection);
  program.set("u_centre", centre);
  program.set("u_radius", static_cast<float>(radius_));
  program.set("u_planet_height_scale", frame.shading.height_scale);
  program.set("u_planet_sea_level", frame.shading.sea_level);
  program.set("u_planet_water", frame.shading.water ? 1 : 0);
  program.set("u_planet_rim", 1.0f);
  program.set("u_sun_direction", sun_direction(frame.shading));
  program.set("u_ambient", frame.shading.ambient);
  program.set("u_sea_level", frame.shading.sea_level);
  set_ground_uniforms(program, planet_bands(frame.shading), frame.wireframe);
  GLint viewport[4] = {0, 0, 1, 1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  program.set("u_pixels_per_radian",
              static_cast<float>(viewport[3]) / (2.0f * std::tan(glm::radians(camera.fov_deg) * 0.5f)));
  program.set("u_target_edge_px", 6.0f);
  program.set("u_max_level", 64.0f);
  faces_.bind(4);
  if (frame.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  program.use();
  patch_array_.bind();
  glPatchParameteri(GL_PATCH_VERTICES, 4);
  {
    std::optional<gl::PrimitiveCounter> counter;
    if (frame.count_triangles) counter.emplace();
    glDrawArraysInstanced(GL_PATCHES, 0, patch_vertex_count_, 6);
    if (counter) last_triangle_count_ = counter->finish();
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  draw_planet_background(space_program_.program(), empty_array_, view_projection, centre, radius_,
                         frame.shading);
  glEnable(GL_CULL_FACE);
  glBindVertexArray(0);
  gl::check_errors("planet drawing");
}

void draw_planet_background(const gl::Program& program, const gl::VertexArray& empty_array,
                            const glm::mat4& view_projection, const glm::vec3& centre, double radius,
                            const ShadingSettings& shading) {
  program.set("u_inverse_view_projection", glm::inverse(view_projection));
  program.set("u_centre", centre);
  program.set("u_radius", static_cast<float>(radius));
  program.set("u_atmosphere", static_cast<float>(radius * 0.012));  // the glow's scale height
  program.set("u_sun_direction", sun_direction(shading));
  program.use();
  glDepthMask(GL_FALSE);
  empty_array.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

ImageRgba8 render_planet_image(PlanetRenderer& planet, const PlanetRenderer::Frame& frame, int width,
                               int height, int samples) {
  OffscreenTarget target(width, height, samples);
  gl::FramebufferScope restore;
  target.bind();
  PlanetRenderer::Frame sized = frame;
  sized.aspect = static_cast<float>(width) / static_cast<float>(height);
  planet.draw(sized);
  return target.read_pixels();
}

}  // namespace relief::render
