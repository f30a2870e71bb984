#include "relief/render/tiled_surface.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"
#include "relief/render/terrain_renderer.hpp"

namespace relief::render {

namespace {
gl::TextureDesc horizon_array_desc(const SurfaceSettings& settings) {
  gl::TextureDesc desc;
  desc.internal_format = GL_RGBA8;
  desc.width = desc.height = settings.tile_samples + 2;
  desc.layers = static_cast<int>(settings.capacity) * 2;
  return desc;
}

gl::TextureDesc light_array_desc(const SurfaceSettings& settings) {
  gl::TextureDesc desc;
  desc.internal_format = GL_RG8;
  desc.width = desc.height = settings.tile_samples + 2;
  desc.layers = static_cast<int>(settings.capacity);
  return desc;
}
}  // namespace

TiledSurface::TiledSurface(const gl::ShaderLibrary& library, const SurfaceSettings& settings,
                           std::unique_ptr<TilePolicy> policy)
    : settings_(settings),
      policy_(std::move(policy)),
      generator_(library),
      tiles_(library, settings.tile_samples, settings.capacity),
      horizon_pass_(library),
      horizons_(horizon_array_desc(settings)),
      light_(light_array_desc(settings)),
      cache_(settings.capacity),
      programs_(library, {{GL_VERTEX_SHADER, "surface.vert.glsl"},
                          {GL_TESS_CONTROL_SHADER, "surface.tesc.glsl"},
                          {GL_TESS_EVALUATION_SHADER, "surface.tese.glsl"},
                          {GL_FRAGMENT_SHADER, "surface.frag.glsl"}}),
      tile_buffer_(gl::Buffer::dynamic(settings.capacity * sizeof(gpu::SurfaceTile))),
      patch_vertices_(std::span<const float>(tile_patch_corners(settings.patches_per_tile))) {
  const auto patch_vertex_count = static_cast<int>(patch_vertices_.size() / (2 * sizeof(float)));
  patch_array_.attach_vertices(0, patch_vertices_, 2 * sizeof(float));
  patch_array_.float_attribute(0, 0, 2, 0);
  GLint max_level = 64;
  glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &max_level);
  max_level_ = std::min(max_level, 64);
  patch_draws_ = patch_draws(patch_vertex_count / 4, 4, max_level_);
}

void TiledSurface::clear() {
  cache_ = TileCache(settings_.capacity);
  drawn_.clear();
  unlit_slots_.clear();
  lit_height_scale_ = -1.0f;  // every slot's light is made again with its new tile
}

void TiledSurface::update(const glm::dvec3& eye, bool fill) {
  const std::vector<TileKey> leaves = policy_->wanted_tiles(eye);
  generated_last_update_ = 0;
  for (;;) {
    const TileCache::Update update =
        cache_.update(leaves, policy_->top_level(), fill ? settings_.capacity : settings_.budget);
    for (const auto& [key, slot] : update.generate) {
      policy_->generate(generator_, key, settings_.tile_samples);
      tiles_.store(generator_.texture(), slot);
      HorizonPass::Source source;
      source.spacing = static_cast<float>(policy_->sample_spacing(key, settings_.tile_samples));
      tiles_.bind();
      horizon_pass_.run_tile(static_cast<int>(slot), source, horizons_, static_cast<int>(slot) * 2);
      unlit_slots_.push_back(slot);
      cache_.mark_ready(key);
      ++generated_last_update_;
    }
    drawn_ = update.draw;
    if (!fill || update.generate.empty()) break;
  }
  pending_tiles_ = static_cast<std::size_t>(
      std::count_if(leaves.begin(), leaves.end(), [&](const TileKey& key) { return !cache_.ready(key); }));
  gl::check_errors("tiled surface update");
}

HeightField TiledSurface::read_tile(const TileKey& key) const {
  const std::optional<std::size_t> slot = cache_.slot(key);
  if (!slot || !cache_.ready(key))
    throw Error("tile " + std::to_string(key.level) + "/" + std::to_string(key.x) + "/" +
                std::to_string(key.z) + " is not resident");
  return tiles_.read(*slot);
}

std::optional<glm::vec2> TiledSurface::tile_range(const TileKey& key) const {
  const std::optional<std::size_t> slot = cache_.slot(key);
  if (!slot || !cache_.ready(key)) return std::nullopt;
  return tiles_.range(*slot);
}

void TiledSurface::draw(const Draw& draw) {
  last_triangle_count_ = 0;
  if (drawn_.empty()) return;
  std::vector<gpu::SurfaceTile> records;
  records.reserve(drawn_.size());
  for (const TileKey& key : drawn_) {
    gpu::SurfaceTile record = policy_->record(key, draw.eye, settings_.tile_samples);
    record.origin_size_layer.w = static_cast<float>(*cache_.slot(key));
    if (!draw.skirts) record.anchor_skirt.w = 0.0f;
    records.push_back(record);
  }
  tile_buffer_.update(0, records.size() * sizeof(gpu::SurfaceTile), records.data());
  if (draw.shadows || draw.ambient_occlusion) {
    if (draw.sun_direction != lit_sun_ || draw.height_scale != lit_height_scale_) {
      horizon_pass_.light(horizons_, light_, 0, static_cast<int>(settings_.capacity), draw.sun_direction,
                          draw.height_scale);
      lit_sun_ = draw.sun_direction;
      lit_height_scale_ = draw.height_scale;
    } else {
      for (std::size_t slot : unlit_slots_)
        horizon_pass_.light(horizons_, light_, static_cast<int>(slot), 1, draw.sun_direction,
                            draw.height_scale);
    }
    unlit_slots_.clear();
  }
  const gl::Program& program =
      programs_.get(ground_defines(draw.wireframe) +
                    gl::shader_defines({{"RELIEF_SURFACE", policy_->geometry()},
                                        {"RELIEF_WATER", draw.water ? 1 : 0},
                                        {"RELIEF_SHOW_LEVELS", draw.show_levels ? 1 : 0},
                                        {"RELIEF_CULL", draw.cull ? 1 : 0},
                                        {"RELIEF_SHADOWS", draw.shadows ? 1 : 0},
                                        {"RELIEF_AMBIENT_OCCLUSION", draw.ambient_occlusion ? 1 : 0},
                                        {"RELIEF_MATERIALS", draw.materials ? 1 : 0},
                                        {"RELIEF_ATMOSPHERE", draw.atmosphere ? 1 : 0},
                                        {"RELIEF_AIR_VOLUME", draw.air_volume ? 1 : 0}}) +
                    tree_shadow_defines(draw.tree_shadows));
  program.set("u_tile_samples", settings_.tile_samples);
  set_tree_shadows(program, draw.tree_shadows);
  if (draw.set_uniforms) draw.set_uniforms(program);
  tiles_.bind();
  light_.bind(RELIEF_UNIT_LIGHT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, RELIEF_BUFFER_SURFACE_TILES, tile_buffer_.id());
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  program.use();
  patch_array_.bind();
  glPatchParameteri(GL_PATCH_VERTICES, 4);
  std::optional<gl::PrimitiveCounter> counter;
  if (draw.count_triangles) counter.emplace();
  draw_patches_instanced(patch_draws_, static_cast<GLsizei>(records.size()));
  if (counter) last_triangle_count_ = counter->finish();
  glBindVertexArray(0);
  gl::check_errors("tiled surface drawing");
}

int TiledSurface::max_level() const {
  return std::clamp((settings_.tile_samples - 1) / settings_.patches_per_tile, 1, max_level_);
}

std::size_t TiledSurface::memory_bytes() const {
  const auto side = static_cast<std::size_t>(settings_.tile_samples + 2);
  return tiles_.memory_bytes() + settings_.capacity * side * side * (8 + 2);
}

TiledSurface::Draw TiledSurface::lit_draw(const glm::dvec3& eye, const ShadingSettings& shading) {
  Draw draw;
  draw.eye = eye;
  draw.water = shading.water;
  draw.shadows = shading.shadows;
  draw.ambient_occlusion = shading.ambient_occlusion;
  draw.atmosphere = shading.atmosphere;
  draw.materials = shading.materials;
  draw.sun_direction = sun_direction(shading);
  draw.height_scale = shading.height_scale;
  return draw;
}

FrameDesc TiledSurface::frame_desc(const glm::mat4& view_projection, const Camera& camera,
                                   const ShadingSettings& shading, float target_edge_px) const {
  FrameDesc desc;
  desc.view_projection = view_projection;
  desc.shading = shading;
  desc.air_distance = camera.far_plane;
  desc.fov_deg = camera.fov_deg;
  desc.target_edge_px = target_edge_px;
  desc.max_level = static_cast<float>(max_level());
  const glm::vec2 viewport = bound_viewport_size();
  desc.viewport_width = viewport.x;
  desc.viewport_height = viewport.y;
  return desc;
}

bool TiledSurface::reload_shaders() {
  const bool drawing = programs_.reload_if_changed();
  const bool generator = generator_.reload_shaders();
  const bool horizons = horizon_pass_.reload_shaders();
  if (generator || horizons) {
    clear();  // its tiles were made by the old programs
    lit_height_scale_ = -1.0f;
  }
  return drawing || generator || horizons;
}

std::string TiledSurface::shader_error() const {
  if (std::string error = programs_.last_error(); !error.empty()) return error;
  if (std::string error = horizon_pass_.shader_error(); !error.empty()) return error;
  return generator_.shader_error();
}

}  // namespace relief::render
