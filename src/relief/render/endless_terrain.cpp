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

std::vector<TileKey> FlatTilePolicy::wanted_tiles(const glm::dvec3& eye) const {
  return select_tiles(settings_.layout, eye.x, eye.z);
}

void FlatTilePolicy::generate(HeightmapGenerator& generator, const TileKey& key, int tile_samples) {
  if (!terrain_) throw Error("FlatTilePolicy::generate before set_terrain");
  const double size = settings_.layout.tile_size(key.level);
  const double spacing = size / (tile_samples - 1);
  noise::SampleGrid grid;
  grid.origin_x = static_cast<double>(key.x) * size - spacing + settings_.noise_origin_x;
  grid.origin_z = static_cast<double>(key.z) * size - spacing + settings_.noise_origin_z;
  grid.spacing = static_cast<float>(spacing);
  grid.size = tile_samples + 2;
  if (settings_.cpu_generation) {
    generator.upload(noise::generate_heightmap_cpu(*terrain_, grid));
  } else {
    generator.generate(*terrain_, grid);
  }
}

gpu::SurfaceTile FlatTilePolicy::record(const TileKey& key, const glm::dvec3& eye, int tile_samples) const {
  const double size = settings_.layout.tile_size(key.level);
  gpu::SurfaceTile tile{};
  // The skirt is deep enough to cover the largest step to a coarser neighbour: a few of its samples.
  tile.anchor_skirt = glm::vec4(static_cast<float>(static_cast<double>(key.x) * size - eye.x), 0.0f,
                                static_cast<float>(static_cast<double>(key.z) * size - eye.z),
                                static_cast<float>(8.0 * size / (tile_samples - 1)));
  tile.origin_size_layer = glm::vec4(0.0f, 0.0f, static_cast<float>(size), 0.0f);
  return tile;
}

EndlessTerrain::EndlessTerrain(const gl::ShaderLibrary& library, const EndlessSettings& settings)
    : settings_(settings),
      surface_(library, surface_settings_of(settings), std::make_unique<FlatTilePolicy>(settings)),
      atmosphere_(library),
      sky_programs_(library, {{GL_VERTEX_SHADER, "sky.vert.glsl"}, {GL_FRAGMENT_SHADER, "sky.frag.glsl"}}) {}

void EndlessTerrain::update(const noise::LayeredTerrain& terrain, double eye_x, double eye_z, bool fill) {
  if (!policy().terrain() || !(*policy().terrain() == terrain)) {
    noise::validate(terrain);
    policy().set_terrain(terrain);
    surface_.clear();
    fill = true;
  }
  surface_.update(glm::dvec3(eye_x, 0.0, eye_z), fill);
}

noise::WorldWindow EndlessTerrain::tile_window(const TileKey& key) const {
  const double size = settings_.layout.tile_size(key.level);
  const double spacing = size / (settings_.tile_samples - 1);
  return {static_cast<double>(key.x) * size - spacing, static_cast<double>(key.z) * size - spacing,
          static_cast<float>(size + 2.0 * spacing)};
}

void EndlessTerrain::draw(const Frame& frame) {
  Camera camera = frame.camera;
  camera.position = glm::vec3(0.0f, 0.0f, 0.0f);  // eye-relative: the eye is the origin
  const glm::mat4 view_projection = camera.projection(frame.aspect) * camera.view();
  FrameDesc desc = surface_.frame_desc(view_projection, camera, frame.shading, settings_.target_edge_px);
  desc.eye_height = static_cast<float>(frame.eye.y);
  desc.world_eye = frame.eye;
  desc.fog_distance = frame.fog_distance;
  frame_block_.set(frame_uniforms(desc));
  if (frame.shading.atmosphere) atmosphere_.prepare(frame_block_.uniforms());

  PipelineState state;  // skirts are seen from both sides: no culling
  state.wireframe = frame.view.wireframe;
  apply_and_clear(state);
  TiledSurface::Draw draw = TiledSurface::lit_draw(frame.eye, frame.shading);
  draw.wireframe = frame.view.wireframe;
  draw.cull = frame.view.cull;
  draw.show_levels = frame.view.show_levels;
  draw.count_triangles = frame.view.count_triangles;
  draw.tree_shadows = frame.view.tree_shadows;
  surface_.draw(draw);

  if (frame.view.sky) {
    apply(PipelineState{});
    draw_background(sky_programs_.get(air_defines(frame.shading)), empty_array_);
  }
  glBindVertexArray(0);
  gl::check_errors("endless terrain drawing");
}

bool EndlessTerrain::reload_shaders() {
  const bool surface = surface_.reload_shaders();
  const bool sky = sky_programs_.reload_if_changed();
  const bool air = atmosphere_.reload_shaders();
  return surface || sky || air;
}

std::string EndlessTerrain::shader_error() const {
  if (std::string error = surface_.shader_error(); !error.empty()) return error;
  if (std::string error = sky_programs_.last_error(); !error.empty()) return error;
  return atmosphere_.shader_error();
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
