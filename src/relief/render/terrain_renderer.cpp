#include "relief/render/terrain_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <glm/trigonometric.hpp>
#include <initializer_list>
#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/core/log.hpp"
#include "relief/gl/debug.hpp"
#include "relief/render/frame_uniforms.hpp"
#include "relief/render/gpu_layout.hpp"
#include "relief/render/tessellation_lod.hpp"

namespace relief::render {

namespace {
// The water plane as cells x cells quads of two triangles, wound like the terrain's strips
// (counter-clockwise seen from above, so back-face culling keeps them): fine enough for the air
// (air_out.glsl) to be worked out at its vertices.
std::vector<float> water_grid(int cells) {
  std::vector<float> corners;
  const float step = 1.0f / static_cast<float>(cells);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const float u0 = static_cast<float>(i) * step, v0 = static_cast<float>(j) * step;
      const float u1 = u0 + step, v1 = v0 + step;
      for (float value : {u0, v0, u1, v1, u1, v0, u0, v0, u0, v1, u1, v1}) corners.push_back(value);
    }
  return corners;
}
constexpr int water_cells = 48;
constexpr std::uint32_t restart_index = 0xffffffffu;  // GL_PRIMITIVE_RESTART_FIXED_INDEX for 32-bit indices

// The tessellated program's switches: the view's wireframe, level overlay and culling.
std::string tess_defines(const TerrainRenderer::View& view) {
  return "#define RELIEF_TESSELLATED 1\n" + ground_defines(view.wireframe) +
         gl::shader_defines(
             {{"RELIEF_SHOW_LEVELS", view.show_levels ? 1 : 0}, {"RELIEF_CULL", view.cull ? 1 : 0}});
}

// RELIEF_MASK_OVERLAY: 0 none, 1 a linear ramp, 2 a ramp of log10.
std::string mask_defines(const TerrainRenderer::Frame& frame) {
  const TerrainRenderer::MaskOverlay& mask = frame.mask;
  return gl::shader_defines({{"RELIEF_MASK_OVERLAY", !mask.texture      ? 0
                                                     : mask.logarithmic ? 2
                                                                        : 1},
                             {"RELIEF_GROUND_MASKS", frame.ground_masks && frame.shading.materials ? 1 : 0}});
}

void set_mask_uniforms(const gl::Program& program, const TerrainRenderer::Frame& frame) {
  if (frame.ground_masks) frame.ground_masks->bind(RELIEF_UNIT_GROUND_MASKS);
  const TerrainRenderer::MaskOverlay& mask = frame.mask;
  if (!mask.texture) return;
  mask.texture->bind(RELIEF_UNIT_MASK_OVERLAY);
  program.set("u_mask_range", glm::vec2(mask.low, mask.high));
}
}  // namespace

TerrainRenderer::TerrainRenderer(const gl::ShaderLibrary& library, int grid_size)
    : terrain_programs_(library,
                        {{GL_VERTEX_SHADER, "terrain.vert.glsl"}, {GL_FRAGMENT_SHADER, "terrain.frag.glsl"}}),
      water_programs_(library,
                      {{GL_VERTEX_SHADER, "water.vert.glsl"}, {GL_FRAGMENT_SHADER, "water.frag.glsl"}}),
      sky_programs_(library, {{GL_VERTEX_SHADER, "sky.vert.glsl"}, {GL_FRAGMENT_SHADER, "sky.frag.glsl"}}),
      atmosphere_(library),
      water_vertices_(std::span<const float>(water_grid(water_cells))),
      horizons_(library),
      library_(&library) {
  water_array_.attach_vertices(0, water_vertices_, 2 * sizeof(float));
  water_array_.float_attribute(0, 0, 2, 0);
  set_grid_size(grid_size);
}

void TerrainRenderer::set_grid_size(int grid_size) {
  if (grid_size < min_grid_size || grid_size > max_grid_size) {
    throw Error("grid size " + std::to_string(grid_size) + " is outside [" + std::to_string(min_grid_size) +
                ", " + std::to_string(max_grid_size) + "]");
  }
  if (grid_size == grid_size_) return;
  const auto n = static_cast<std::size_t>(grid_size);
  std::vector<float> vertices;
  vertices.reserve(n * n * 2);
  const float last = static_cast<float>(grid_size - 1);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      vertices.push_back(static_cast<float>(i) / last);
      vertices.push_back(static_cast<float>(j) / last);
    }
  }
  // One triangle strip per row of quads, separated by the primitive-restart index; each strip's first
  // triangle (i, j), (i, j + 1), (i + 1, j) is counter-clockwise seen from above (+y), the front face. A
  // strip shades each vertex about once where separate triangles make llvmpipe shade it up to six times.
  std::vector<std::uint32_t> indices;
  indices.reserve((n - 1) * (2 * n + 1));
  for (std::size_t j = 0; j + 1 < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      indices.push_back(static_cast<std::uint32_t>(j * n + i));
      indices.push_back(static_cast<std::uint32_t>((j + 1) * n + i));
    }
    indices.push_back(restart_index);
  }
  grid_vertices_ = std::make_unique<gl::Buffer>(std::span<const float>(vertices));
  grid_indices_ = std::make_unique<gl::Buffer>(std::span<const std::uint32_t>(indices));
  grid_array_.attach_vertices(0, *grid_vertices_, 2 * sizeof(float));
  grid_array_.float_attribute(0, 0, 2, 0);
  grid_array_.attach_indices(*grid_indices_);
  index_count_ = indices.size();
  triangle_count_ = (n - 1) * (n - 1) * 2;
  grid_size_ = grid_size;
}

std::size_t TerrainRenderer::triangle_count() const {
  return triangle_count_;
}

bool TerrainRenderer::reload_shaders() {
  const bool terrain = terrain_programs_.reload_if_changed();
  const bool water = water_programs_.reload_if_changed();
  const bool sky = sky_programs_.reload_if_changed();
  const bool air = atmosphere_.reload_shaders();
  const bool tess = tess_programs_ && tess_programs_->reload_if_changed();
  const bool ranges = ranges_program_ && ranges_program_->reload_if_changed();
  const bool horizons = horizons_.reload_shaders();
  if (ranges) ranges_generation_ = -1;
  return terrain || water || sky || tess || ranges || horizons || air;
}

std::string TerrainRenderer::shader_error() const {
  if (const std::string error = terrain_programs_.last_error(); !error.empty()) return error;
  if (const std::string error = tess_programs_ ? tess_programs_->last_error() : ""; !error.empty())
    return error;
  for (const gl::ProgramVariants* programs : {&water_programs_, &sky_programs_})
    if (std::string error = programs->last_error(); !error.empty()) return error;
  if (std::string error = atmosphere_.shader_error(); !error.empty()) return error;
  for (const gl::ReloadableProgram* program :
       std::initializer_list<const gl::ReloadableProgram*>{ranges_program_.get()})
    if (program && !program->last_error().empty()) return program->last_error();
  return {};
}

bool TerrainRenderer::tessellation_available() {
  if (tessellation_available_) return *tessellation_available_;
  GLint max_level = 0;
  glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &max_level);
  (void)glGetError();  // a context without tessellation reports GL_INVALID_ENUM here
  max_tess_level_ = std::min(max_level, 64);
  // RELIEF_NO_TESSELLATION=1 pretends the driver has none, so the fallback is tested on any machine.
  const char* disabled = std::getenv("RELIEF_NO_TESSELLATION");
  if (disabled && std::string(disabled) == "1") max_tess_level_ = 0;
  bool available = max_tess_level_ > 0;
  if (available) {
    try {
      tess_programs_ = std::make_unique<gl::ProgramVariants>(
          *library_, std::vector<gl::ShaderStage>{{GL_VERTEX_SHADER, "terrain_tess.vert.glsl"},
                                                  {GL_TESS_CONTROL_SHADER, "terrain.tesc.glsl"},
                                                  {GL_TESS_EVALUATION_SHADER, "terrain.tese.glsl"},
                                                  {GL_FRAGMENT_SHADER, "terrain.frag.glsl"}});
      // Built now, not at the first draw, so that a driver that cannot build it falls back to the grid.
      (void)tess_programs_->get(tess_defines(View{}));
      ranges_program_ = std::make_unique<gl::ReloadableProgram>(
          *library_, std::vector<gl::ShaderStage>{{GL_COMPUTE_SHADER, "patch_ranges.comp.glsl"}});
    } catch (const Error& error) {
      log::warning(std::string("tessellation shaders failed to build: ") + error.what());
      available = false;
    }
  }
  if (!available)
    log::warning("tessellation is not available here: drawing the terrain as a grid (--lod grid)");
  tessellation_available_ = available;
  return available;
}

// Patch corners as separate vertices (4 per patch, GL_PATCHES), and each patch's height range, made
// again when the patch count or the height map changes.
void TerrainRenderer::prepare_patches(const Frame& frame) {
  const int patches = frame.lod.patches;
  if (patches != patches_) {
    std::vector<float> corners;
    corners.reserve(static_cast<std::size_t>(patches) * static_cast<std::size_t>(patches) * 8);
    const float step = 1.0f / static_cast<float>(patches);
    for (int j = 0; j < patches; ++j) {
      for (int i = 0; i < patches; ++i) {
        const float u0 = static_cast<float>(i) * step, v0 = static_cast<float>(j) * step;
        // The last row and column end exactly at 1, the window's edge.
        const float u1 = i + 1 == patches ? 1.0f : static_cast<float>(i + 1) * step;
        const float v1 = j + 1 == patches ? 1.0f : static_cast<float>(j + 1) * step;
        for (float value : {u0, v0, u1, v0, u1, v1, u0, v1}) corners.push_back(value);
      }
    }
    patch_vertices_ = std::make_unique<gl::Buffer>(std::span<const float>(corners));
    patch_array_.attach_vertices(0, *patch_vertices_, 2 * sizeof(float));
    patch_array_.float_attribute(0, 0, 2, 0);
    patch_ranges_ = std::make_unique<gl::Buffer>(
        static_cast<std::size_t>(patches) * static_cast<std::size_t>(patches) * 2 * sizeof(float), nullptr);
    patches_ = patches;
    patch_draws_ = patch_draws(patches * patches, 4, max_tess_level_);
    ranges_generation_ = -1;
  }
  if (ranges_heightmap_ != frame.heightmap || ranges_generation_ != frame.heightmap_generation) {
    const gl::Program& ranges = ranges_program_->program();
    ranges.set("u_patches", patches_);
    frame.heightmap->bind(RELIEF_UNIT_HEIGHTMAP);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, RELIEF_BUFFER_PATCH_RANGES, patch_ranges_->id());
    ranges.use();
    glDispatchCompute(static_cast<GLuint>((patches_ * patches_ + 63) / 64), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    ranges_heightmap_ = frame.heightmap;
    ranges_generation_ = frame.heightmap_generation;
  }
}

void TerrainRenderer::draw_tessellated(const Frame& frame) {
  const gl::Program& terrain =
      tess_programs_->get(tess_defines(frame.view) + mask_defines(frame) + light_defines(frame.shading) +
                          tree_shadow_defines(frame.view.tree_shadows));
  set_window_uniforms(terrain, frame);
  set_mask_uniforms(terrain, frame);
  set_tree_shadows(terrain, frame.view.tree_shadows);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, RELIEF_BUFFER_PATCH_RANGES, patch_ranges_->id());
  terrain.use();
  patch_array_.bind();
  glPatchParameteri(GL_PATCH_VERTICES, 4);
  glMultiDrawArrays(GL_PATCHES, patch_draws_.first.data(), patch_draws_.count.data(),
                    static_cast<GLsizei>(patch_draws_.first.size()));
}

void TerrainRenderer::set_window_uniforms(const gl::Program& program, const Frame& frame) const {
  program.set("u_origin", glm::vec2(frame.window.origin_x, frame.window.origin_z));
  program.set("u_extent", frame.window.extent);
  if (frame.shading.shadows || frame.shading.ambient_occlusion)
    program.set("u_horizon_extent", horizons_.covered_extent());
}

void draw_patches_instanced(const PatchDraws& draws, GLsizei instances) {
  for (std::size_t i = 0; i < draws.first.size(); ++i)
    glDrawArraysInstanced(GL_PATCHES, draws.first[i], draws.count[i], instances);
}

void draw_background(const gl::Program& program, const gl::VertexArray& empty_array) {
  PipelineState state;
  state.depth_write = false;
  apply(state);
  program.use();
  empty_array.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  apply(PipelineState{});
}

std::string ground_defines(bool wireframe) {
  return gl::shader_defines({{"RELIEF_WIREFRAME", wireframe ? 1 : 0}});
}

std::string air_defines(const ShadingSettings& shading, bool air_volume) {
  return gl::shader_defines(
      {{"RELIEF_ATMOSPHERE", shading.atmosphere ? 1 : 0}, {"RELIEF_AIR_VOLUME", air_volume ? 1 : 0}});
}

std::string light_defines(const ShadingSettings& shading, bool air_volume) {
  return gl::shader_defines({{"RELIEF_SHADOWS", shading.shadows ? 1 : 0},
                             {"RELIEF_AMBIENT_OCCLUSION", shading.ambient_occlusion ? 1 : 0},
                             {"RELIEF_MATERIALS", shading.materials ? 1 : 0}}) +
         air_defines(shading, air_volume);
}

ShadingSettings planet_bands(ShadingSettings shading) {
  shading.beach_height *= 10.0f;
  shading.rock_height *= 8.0f;
  shading.snow_height *= 15.0f;
  return shading;
}

void TerrainRenderer::draw(const Frame& frame) {
  if (!frame.heightmap) throw Error("TerrainRenderer::draw needs a height map");
  const bool tessellated = frame.lod.mode == LodMode::tess && tessellation_available();
  FrameDesc desc;
  desc.view_projection = frame.camera.projection(frame.aspect) * frame.camera.view();
  desc.eye = frame.camera.position;
  desc.shading = frame.shading;
  desc.fog_distance = frame.window.extent;
  desc.air_distance = frame.camera.far_plane;
  desc.fov_deg = frame.camera.fov_deg;
  desc.target_edge_px = frame.lod.target_edge_px;
  // No finer than the height map's samples along a patch's edge: vertices between samples add nothing
  // the bilinear surface does not already show (and close up they were most of the triangles).
  desc.max_level = static_cast<float>(std::clamp(
      (frame.heightmap->width() - 1) / std::max(frame.lod.patches, 1), 1, std::max(max_tess_level_, 1)));
  const glm::vec2 viewport = bound_viewport_size();
  desc.viewport_width = viewport.x;
  desc.viewport_height = viewport.y;
  frame_block_.set(frame_uniforms(desc));
  if (frame.shading.atmosphere) atmosphere_.prepare(frame_block_.uniforms());

  // Ground seen from below is never wanted, and culling it saves llvmpipe a quarter of the frame:
  // slopes facing away from the camera are dropped before rasterisation.
  PipelineState terrain_state;
  terrain_state.cull_back_faces = true;
  terrain_state.wireframe = frame.view.wireframe;
  apply_and_clear(terrain_state);

  if (tessellated) prepare_patches(frame);
  if (frame.shading.shadows || frame.shading.ambient_occlusion) {
    horizons_.update(*frame.heightmap, frame.heightmap_generation, frame.window, sun_direction(frame.shading),
                     frame.shading.height_scale);
    horizons_.bind();
  }
  frame.heightmap->bind(RELIEF_UNIT_HEIGHTMAP);
  std::optional<gl::PrimitiveCounter> counter;
  if (frame.view.count_triangles) counter.emplace();
  if (tessellated) {
    draw_tessellated(frame);
  } else {
    const gl::Program& terrain =
        terrain_programs_.get(ground_defines(frame.view.wireframe) + mask_defines(frame) +
                              light_defines(frame.shading) + tree_shadow_defines(frame.view.tree_shadows));
    set_window_uniforms(terrain, frame);
    set_mask_uniforms(terrain, frame);
    set_tree_shadows(terrain, frame.view.tree_shadows);
    terrain.use();
    grid_array_.bind();
    glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    glDrawElements(GL_TRIANGLE_STRIP, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
  }
  if (counter) last_triangle_count_ = counter->finish();
  last_mode_ = tessellated ? LodMode::tess : LodMode::grid;
  apply(PipelineState{});

  // The sky goes after the terrain, at the far plane: the depth test leaves only the pixels no terrain
  // covers to its (costly) shader.
  if (frame.view.sky) draw_background(sky_programs_.get(air_defines(frame.shading)), empty_array_);

  if (frame.shading.water && !frame.view.wireframe) {
    const gl::Program& water = water_programs_.get(air_defines(frame.shading));
    set_window_uniforms(water, frame);
    water.use();
    PipelineState water_state;
    water_state.cull_back_faces = true;
    water_state.blend = true;
    apply(water_state);
    water_array_.bind();
    glDrawArrays(GL_TRIANGLES, 0, 6 * water_cells * water_cells);
    apply(PipelineState{});
  }
  glBindVertexArray(0);
  gl::check_errors("terrain drawing");
}

}  // namespace relief::render
