#include "relief/render/heightmap_generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"
#include "relief/noise/planet.hpp"

namespace relief::render {

namespace {
// Two triangles from (-1, -1, 0) to (1, 1, 0).
constexpr std::array<float, 18> quad_vertices = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0};
}  // namespace

HeightmapGenerator::HeightmapGenerator(const gl::ShaderLibrary& library)
    : programs_(library, {{GL_VERTEX_SHADER, "fullscreen_quad.vert.glsl"},
                          {GL_FRAGMENT_SHADER, "heightmap.frag.glsl"}}),
      quad_(std::span<const float>(quad_vertices)) {
  vertex_array_.attach_vertices(0, quad_, 3 * sizeof(float));
  vertex_array_.float_attribute(0, 0, 3, 0);
}

HeightmapGenerator::Target HeightmapGenerator::make_target(int size) {
  gl::TextureDesc desc;
  desc.internal_format = GL_R32F;  // unclamped float heights in metres
  desc.width = size;
  desc.height = size;
  desc.min_filter = GL_LINEAR;
  desc.mag_filter = GL_LINEAR;
  desc.wrap = GL_CLAMP_TO_EDGE;
  Target target{std::make_unique<gl::Texture>(desc), std::make_unique<gl::Framebuffer>()};
  target.framebuffer->attach_color(*target.texture);
  target.framebuffer->check_complete();
  return target;
}

void HeightmapGenerator::generate(const noise::LayeredTerrain& terrain, const noise::WorldWindow& window,
                                  int size) {
  noise::validate(window);
  noise::validate_heightmap_size(size);
  const noise::MapAnchor anchor = noise::map_anchor(window.origin_x, window.origin_z);
  generate(terrain,
           Placement{anchor.x, anchor.z, anchor.offset_x, anchor.offset_z, window.extent, 0.0f, size},
           front_);
}

void HeightmapGenerator::generate_rows(const noise::LayeredTerrain& terrain, const noise::WorldWindow& window,
                                       int size, int first_row, int row_count) {
  noise::validate(window);
  noise::validate_heightmap_size(size);
  if (first_row < 0 || row_count < 1 || first_row + row_count > size)
    throw Error("rows " + std::to_string(first_row) + " + " + std::to_string(row_count) +
                " are outside a map of " + std::to_string(size));
  const noise::MapAnchor anchor = noise::map_anchor(window.origin_x, window.origin_z);
  generate(terrain,
           Placement{anchor.x, anchor.z, anchor.offset_x, anchor.offset_z, window.extent, 0.0f, size},
           staging_, Rows{first_row, row_count});
}

void HeightmapGenerator::publish_staged() {
  if (!staging_.result.texture) throw Error("HeightmapGenerator::publish_staged: nothing was staged");
  // A swap, not a copy: copying 64 MiB (a 4097² map) takes llvmpipe longer than a frame. The old map's
  // textures become the next staging ones, so a map of the same size allocates nothing.
  std::swap(front_, staging_);
}

void HeightmapGenerator::generate(const noise::LayeredTerrain& terrain, const noise::SampleGrid& grid) {
  noise::validate(grid);
  const noise::MapAnchor anchor = noise::map_anchor(grid.origin_x, grid.origin_z);
  generate(terrain,
           Placement{anchor.x, anchor.z, anchor.offset_x, anchor.offset_z,
                     grid.spacing * static_cast<float>(grid.size - 1), grid.spacing, grid.size},
           front_);
}

void HeightmapGenerator::generate_planet_tile(const noise::LayeredTerrain& terrain, double radius, int face,
                                              double u0, double v0, double spacing, int size) {
  if (face < 0 || face > 5) throw Error("cube face " + std::to_string(face) + " is outside [0, 5]");
  noise::validate_heightmap_size(size);
  if (!std::isfinite(u0) || !std::isfinite(v0) || !std::isfinite(spacing) || spacing <= 0.0)
    throw Error("planet tile at (" + std::to_string(u0) + ", " + std::to_string(v0) + ") with spacing " +
                std::to_string(spacing) + " is not a finite tile");
  const double half = 0.5 * static_cast<double>(size - 1) * spacing;
  generate(terrain,
           Placement{0.0, 0.0, 0.0f, 0.0f, 1.0f, 0.0f, size, face, radius, u0 + half, v0 + half,
                     static_cast<float>(spacing)},
           front_);
}

void HeightmapGenerator::generate(const noise::LayeredTerrain& terrain, const Placement& placement,
                                  Targets& targets, std::optional<Rows> rows) {
  noise::validate(terrain);
  const int size = placement.size;
  if (!targets.result.texture || targets.result.texture->width() != size)
    targets = Targets{make_target(size), {}, {}};
  const std::size_t count = terrain.layers.size();
  if (count > 1 && !targets.scratch.texture) targets.scratch = make_target(size);
  const bool masked = std::any_of(terrain.layers.begin() + 1, terrain.layers.end(),
                                  [](const auto& layer) { return layer.blend == noise::LayerBlend::mask; });
  if (masked && !targets.mask.texture) targets.mask = make_target(size);

  // Pass i writes the result when count - 1 - i is even, so the last pass always does. Every pass reads
  // only the texel it writes, so a band of rows goes through all the passes on its own.
  auto target_of = [&](std::size_t i) -> const Target& {
    return (count - 1 - i) % 2 == 0 ? targets.result : targets.scratch;
  };
  for (std::size_t i = 0; i < count; ++i) {
    const noise::TerrainLayer& layer = terrain.layers[i];
    const bool uses_mask = i > 0 && layer.blend == noise::LayerBlend::mask;
    if (uses_mask)
      draw_pass(layer.mask_noise, layer.mask_shape, std::nullopt, nullptr, nullptr, placement, targets.mask,
                rows);
    draw_pass(layer.noise, layer.shape, i == 0 ? std::nullopt : std::optional(layer.blend),
              i == 0 ? nullptr : target_of(i - 1).texture.get(),
              uses_mask ? targets.mask.texture.get() : nullptr, placement, target_of(i), rows);
  }
}

void HeightmapGenerator::draw_pass(const noise::FbmParams& noise, const noise::LayerShape& shape,
                                   std::optional<noise::LayerBlend> blend, const gl::Texture* below,
                                   const gl::Texture* mask, const Placement& placement, const Target& target,
                                   std::optional<Rows> rows) {
  const int size = placement.size;
  // llvmpipe runs both sides of a branch on a uniform, so the flat map and the planet are two programs.
  const bool planet = placement.planet_face >= 0;
  const std::string placement_defines = planet                     ? "#define RELIEF_PLANET 1\n"
                                        : placement.spacing > 0.0f ? "#define RELIEF_SAMPLE_GRID 1\n"
                                                                   : "";
  const gl::Program& program =
      programs_.get(noise, layer_defines(shape, noise.amplitude, blend) + placement_defines);
  // Both anchor the noise in double: the map at its anchor, a planet tile at its centre on the sphere.
  const noise::Fbm fbm(noise);
  if (planet) {
    const auto face = static_cast<noise::CubeFace>(placement.planet_face);
    const noise::Direction centre =
        noise::cube_point(face, placement.planet_u_centre, placement.planet_v_centre);
    const noise::Direction on_sphere = noise::cube_to_sphere(centre);
    const double r = placement.planet_radius;
    set_fbm_uniforms(program, noise, fbm.anchor(on_sphere.x * r, on_sphere.y * r, on_sphere.z * r));
    program.set("u_planet_centre", glm::vec3(static_cast<float>(centre.x), static_cast<float>(centre.y),
                                             static_cast<float>(centre.z)));
  } else {
    set_fbm_uniforms(program, noise, fbm.anchor(placement.anchor_x, placement.anchor_z));
  }
  set_layer_uniforms(program, shape, noise.amplitude);
  program.set("u_origin", glm::vec2(placement.origin_x, placement.origin_z));
  program.set("u_extent", placement.extent);
  program.set("u_spacing", placement.spacing);
  program.set("u_planet_face", placement.planet_face);
  program.set("u_planet_radius", static_cast<float>(placement.planet_radius));
  program.set("u_planet_centre_texel", 0.5f * static_cast<float>(size - 1));
  program.set("u_planet_uv_spacing", placement.planet_spacing);
  program.set("u_inverse_last", 1.0f / static_cast<float>(size - 1));
  noise_textures_.get(noise.seed).bind();
  if (below) below->bind(2);
  if (mask) mask->bind(3);

  gl::FramebufferScope restore;  // viewport and framebuffer binding come back at the end of the pass
  target.framebuffer->bind();
  glViewport(0, 0, size, size);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  if (rows) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, rows->first, size, rows->count);
  }
  program.use();
  vertex_array_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glBindVertexArray(0);
  if (rows) glDisable(GL_SCISSOR_TEST);
  gl::check_errors("height map generation");
}

void HeightmapGenerator::reserve_staging(int size) {
  noise::validate_heightmap_size(size);
  if (!staging_.result.texture || staging_.result.texture->width() != size)
    staging_ = Targets{make_target(size), {}, {}};
}

void HeightmapGenerator::upload_staged_rows(const HeightField& heights, int first_row, int row_count) {
  const int size = heights.width();
  if (heights.height() != size ||
      heights.size() != static_cast<std::size_t>(size) * static_cast<std::size_t>(size) || first_row < 0 ||
      row_count < 1 || first_row + row_count > size)
    throw Error("HeightmapGenerator::upload_staged_rows: rows " + std::to_string(first_row) + " + " +
                std::to_string(row_count) + " of a " + std::to_string(size) + " map");
  if (!staging_.result.texture || staging_.result.texture->width() != size)
    staging_ = Targets{make_target(size), {}, {}};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(staging_.result.texture->id(), 0, 0, first_row, size, row_count, GL_RED, GL_FLOAT,
                      &heights.at(0, first_row));
  gl::check_errors("staged height map upload");
}

void HeightmapGenerator::read_staged_rows(HeightField& heights, int first_row, int row_count) const {
  const int size = heights.width();
  if (!staging_.result.texture || staging_.result.texture->width() != size || heights.height() != size ||
      heights.size() != static_cast<std::size_t>(size) * static_cast<std::size_t>(size) || first_row < 0 ||
      row_count < 1 || first_row + row_count > size)
    throw Error("HeightmapGenerator::read_staged_rows: rows " + std::to_string(first_row) + " + " +
                std::to_string(row_count) + " of a " + std::to_string(size) + " map");
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  const auto bytes = static_cast<GLsizei>(static_cast<std::size_t>(size) *
                                          static_cast<std::size_t>(row_count) * sizeof(float));
  glGetTextureSubImage(staging_.result.texture->id(), 0, 0, first_row, 0, size, row_count, 1, GL_RED,
                       GL_FLOAT, bytes, &heights.at(0, first_row));
  gl::check_errors("staged height map read back");
}

void HeightmapGenerator::upload(const HeightField& heights) {
  if (heights.width() != heights.height())
    throw Error("HeightmapGenerator::upload: a height map is square, not " + std::to_string(heights.width()) +
                " x " + std::to_string(heights.height()));
  noise::validate_heightmap_size(heights.width());
  if (!front_.result.texture || front_.result.texture->width() != heights.width())
    front_ = Targets{make_target(heights.width()), {}, {}};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(front_.result.texture->id(), 0, 0, 0, heights.width(), heights.height(), GL_RED,
                      GL_FLOAT, heights.data());
  gl::check_errors("height map upload");
}

HeightField HeightmapGenerator::read_back() const {
  const gl::Texture& texture = *front_.result.texture;
  HeightField heights(texture.width(), texture.height());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(texture.id(), 0, GL_RED, GL_FLOAT, static_cast<GLsizei>(heights.size() * sizeof(float)),
                    heights.data());
  return heights;
}

}  // namespace relief::render
