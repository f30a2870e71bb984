#include "relief/render/endless_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <string>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/tessellation_lod.hpp"

namespace relief::render {

EndlessTerrain::EndlessTerrain(const gl::ShaderLibrary& library, const EndlessSettings& settings)
    : settings_(settings),
      generator_(library),
      tiles_(library, settings.tile_samples, settings.capacity),
      cache_(settings.capacity),
      programs_(library, {{GL_VERTEX_SHADER, "tile.vert.glsl"},
                          {GL_TESS_CONTROL_SHADER, "tile.tesc.glsl"},
                          {GL_TESS_EVALUATION_SHADER, "tile.tese.glsl"},
                          {GL_FRAGMENT_SHADER, "tile.frag.glsl"}}),
      sky_program_(library, {{GL_VERTEX_SHADER, "sky.vert.glsl"}, {GL_FRAGMENT_SHADER, "sky.frag.glsl"}}),
      tile_buffer_(gl::Buffer::dynamic(settings.capacity * sizeof(TileGpu))),
      patch_vertices_(std::span<const float>(tile_patch_corners(settings.patches_per_tile))) {
  patch_vertex_count_ = static_cast<int>(patch_vertices_.size() / (2 * sizeof(float)));
  patch_array_.attach_vertices(0, patch_vertices_, 2 * sizeof(float));
  patch_array_.float_attribute(0, 0, 2, 0);
  GLint max_level = 64;
  glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &max_level);
  max_level_ = std::min(max_level, 64);
  patch_draws_ = patch_draws(patch_vertex_count_ / 4, 4, max_level_);
}

std::size_t EndlessTerrain::memory_bytes() const {
  return tiles_.memory_bytes();
}

void EndlessTerrain::update(const noise::LayeredTerrain& terrain, double eye_x, double eye_z, bool fill) {
  if (!terrain_ || !(*terrain_ == terrain)) {
    noise::validate(terrain);
    terrain_ = terrain;
    cache_ = TileCache(settings_.capacity);
    fill = true;
  }
  const std::vector<TileKey> leaves = select_tiles(settings_.layout, eye_x, eye_z);
  const int top = settings_.layout.levels - 1;
  generated_last_update_ = 0;
  for (;;) {
    const TileCache::Update update = cache_.update(leaves, top, fill ? settings_.capacity : settings_.budget);
    for (const auto& [key, slot] : update.generate) {
      const double size = settings_.layout.tile_size(key.level);
      const double spacing = size / (settings_.tile_samples - 1);
      noise::SampleGrid grid;
      grid.origin_x = static_cast<double>(key.x) * size - spacing + settings_.noise_origin_x;
      grid.origin_z = static_cast<double>(key.z) * size - spacing + settings_.noise_origin_z;
      grid.spacing = static_cast<float>(spacing);
      grid.size = settings_.tile_samples + 2;
      if (settings_.cpu_generation) {
        generator_.upload(noise::generate_heightmap_cpu(*terrain_, grid));
      } else {
        generator_.generate(*terrain_, grid);
      }
      tiles_.store(generator_.texture(), slot);
      cache_.mark_ready(key);
      ++generated_last_update_;
    }
    drawn_ = update.draw;
    if (!fill || update.generate.empty()) break;
  }
  pending_tiles_ = static_cast<std::size_t>(
      std::count_if(leaves.begin(), leaves.end(), [&](const TileKey& key) { return !cache_.ready(key); }));
  gl::check_errors("endless terrain update");
}

HeightField EndlessTerrain::read_tile(const TileKey& key) const {
  const std::optional<std::size_t> slot = cache_.slot(key);
  if (!slot || !cache_.ready(key))
    throw Error("tile " + std::to_string(key.level) + "/" + std::to_string(key.x) + "/" +
                std::to_string(key.z) + " is not resident");
  return tiles_.read(*slot);
}

noise::WorldWindow EndlessTerrain::tile_window(const TileKey& key) const {
  const double size = settings_.layout.tile_size(key.level);
  const double spacing = size / (settings_.tile_samples - 1);
  return {static_cast<double>(key.x) * size - spacing, static_cast<double>(key.z) * size - spacing,
          static_cast<float>(size + 2.0 * spacing)};
}

void EndlessTerrain::draw(const Frame& frame) {
  Camera camera = frame.camera;
  camera.position = glm::vec3(0.0f, 0.0f, 0.0f);  // camera-relative: the eye is the origin
  const glm::mat4 view_projection = camera.projection(frame.aspect) * camera.view();

  std::vector<TileGpu> tiles;
  tiles.reserve(drawn_.size());
  for (const TileKey& key : drawn_) {
    const double size = settings_.layout.tile_size(key.level);
    const std::size_t slot = *cache_.slot(key);
    // The skirt is deep enough to cover the largest step to a coarser neighbour: a few of its samples.
    tiles.push_back({static_cast<float>(static_cast<double>(key.x) * size - frame.eye.x),
                     static_cast<float>(static_cast<double>(key.z) * size - frame.eye.z),
                     static_cast<float>(size), static_cast<float>(slot), 0.0f, 0.0f,
                     static_cast<float>(8.0 * size / (settings_.tile_samples - 1)), 0.0f});
  }

  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);  // skirts are seen from both sides
  std::optional<gl::PrimitiveCounter> counter;
  if (frame.view.count_triangles) counter.emplace();
  if (!tiles.empty()) {
    tile_buffer_.update(0, tiles.size() * sizeof(TileGpu), tiles.data());
    const gl::Program& program =
        programs_.get(ground_defines(frame.view.wireframe) +
                      gl::shader_defines({{"RELIEF_WATER", frame.shading.water ? 1 : 0},
                                          {"RELIEF_SHOW_LEVELS", frame.view.show_levels ? 1 : 0},
                                          {"RELIEF_CULL", frame.view.cull ? 1 : 0}}));
    const float eye_height = static_cast<float>(frame.eye.y);
    program.set("u_view_projection", view_projection);
    program.set("u_eye_height", eye_height);
    program.set("u_tile_samples", settings_.tile_samples);
    program.set("u_sea_level", frame.shading.sea_level);
    program.set("u_height_scale", frame.shading.height_scale);
    program.set("u_sun_direction", sun_direction(frame.shading));
    program.set("u_eye", glm::vec3(0.0f));
    program.set("u_fog_density", frame.shading.fog_density);
    program.set("u_extent", frame.fog_distance);
    program.set("u_ambient", frame.shading.ambient);
    set_ground_uniforms(program, frame.shading);
    set_tessellation_uniforms(program, view_projection, camera.fov_deg, settings_.target_edge_px,
                              static_cast<float>(max_level_));
    tiles_.bind();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, tile_buffer_.id());
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    if (frame.view.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    program.use();
    patch_array_.bind();
    glPatchParameteri(GL_PATCH_VERTICES, 4);
    draw_patches_instanced(patch_draws_, static_cast<GLsizei>(tiles.size()));
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  if (counter) last_triangle_count_ = counter->finish();
  glEnable(GL_CULL_FACE);

  if (frame.view.sky) {
    const gl::Program& sky = sky_program_.program();
    sky.set("u_sun_direction", sun_direction(frame.shading));
    sky.set("u_eye", glm::vec3(0.0f));
    sky.set("u_inverse_view_projection", glm::inverse(view_projection));
    draw_background(sky, empty_array_);
  }
  glBindVertexArray(0);
  gl::check_errors("endless terrain drawing");
}

bool EndlessTerrain::reload_shaders() {
  const bool drawing = programs_.reload_if_changed();
  const bool sky = sky_program_.reload_if_changed();
  const bool generator = generator_.reload_shaders();
  if (generator) terrain_.reset();  // its tiles were made by the old program: all made again at update()
  return drawing || sky || generator;
}

std::string EndlessTerrain::shader_error() const {
  if (const std::string error = programs_.last_error(); !error.empty()) return error;
  if (!sky_program_.last_error().empty()) return sky_program_.last_error();
  return generator_.shader_error();
}

ImageRgba8 render_endless_image(EndlessTerrain& terrain, const EndlessTerrain::Frame& frame, int width,
                                int height, int samples,
                                const std::function<void(const EndlessTerrain::Frame&)>& also) {
  OffscreenTarget target(width, height, samples);
  gl::FramebufferScope restore;
  target.bind();
  EndlessTerrain::Frame sized = frame;
  sized.aspect = static_cast<float>(width) / static_cast<float>(height);
  terrain.draw(sized);
  if (also) also(sized);
  return target.read_pixels();
}

}  // namespace relief::render
