#include "relief/render/horizon_pass.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"
#include "relief/render/gpu_layout.hpp"

namespace relief::render {

HorizonPass::HorizonPass(const gl::ShaderLibrary& library)
    : programs_(library, {{GL_COMPUTE_SHADER, "horizon.comp.glsl"}}),
      light_program_(library, {{GL_COMPUTE_SHADER, "surface_light.comp.glsl"}}) {}

void HorizonPass::light(const gl::Texture& horizons, const gl::Texture& light, int first_slot, int slots,
                        const glm::vec3& sun_direction, float height_scale) {
  if (slots <= 0) return;
  const gl::Program& program = light_program_.program();
  program.set("u_sun_direction", sun_direction);
  program.set("u_height_scale", height_scale);
  program.set("u_first_slot", first_slot);
  horizons.bind(RELIEF_UNIT_HORIZONS);
  glBindImageTexture(0, light.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG8);
  program.use();
  glDispatchCompute(static_cast<GLuint>((light.width() + 7) / 8),
                    static_cast<GLuint>((light.height() + 7) / 8), static_cast<GLuint>(slots));
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  gl::check_errors("surface light pass");
}

bool HorizonPass::reload_shaders() {
  const bool sweep = programs_.reload_if_changed();
  const bool light = light_program_.reload_if_changed();
  return sweep || light;
}

std::string HorizonPass::shader_error() const {
  if (std::string error = programs_.last_error(); !error.empty()) return error;
  return light_program_.last_error();
}

void HorizonPass::sweep(const gl::Program& program, const Source& source, const gl::Texture& out, int layer,
                        int first, int count) {
  const int size = out.width();
  const auto lines = static_cast<std::size_t>(2 * size - 1);
  const std::size_t hull_bytes = lines * static_cast<std::size_t>(size) * 2 * sizeof(float);
  if (!hull_ || hull_->size() < hull_bytes) hull_ = std::make_unique<gl::Buffer>(hull_bytes, nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, RELIEF_BUFFER_HORIZON_HULL, hull_->id());
  program.set("u_size", size);
  program.set("u_stride", source.stride);
  program.set("u_output_layer", layer);
  glBindImageTexture(0, out.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA8);
  program.use();
  const float metres = source.spacing * static_cast<float>(source.stride);
  for (int k = first; k < first + count; ++k) {
    const terrain::LatticeStep step = terrain::horizon_step(k);
    program.set("u_step", glm::ivec2(step.x, step.y));
    program.set("u_direction", k);
    program.set("u_step_metres", metres * ((step.x != 0 && step.y != 0) ? std::sqrt(2.0f) : 1.0f));
    const int lines_here = (step.x != 0 ? size : 0) + (step.y != 0 ? (step.x != 0 ? size - 1 : size) : 0);
    glDispatchCompute(static_cast<GLuint>((lines_here + 63) / 64), 1, 1);
    // The next direction reuses the hull scratch and adds its channel to the same texels.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                  GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  gl::check_errors("horizon pass");
}

void HorizonPass::run(const gl::Texture& heightmap, const Source& source, const gl::Texture& out, int layer,
                      int first, int count) {
  heightmap.bind(RELIEF_UNIT_HEIGHTMAP);
  sweep(programs_.get(gl::shader_defines({{"RELIEF_HORIZON_TILES", 0}})), source, out, layer, first, count);
}

void HorizonPass::run_tile(int source_layer, const Source& source, const gl::Texture& out, int layer) {
  const gl::Program& program = programs_.get(gl::shader_defines({{"RELIEF_HORIZON_TILES", 1}}));
  program.set("u_source_layer", source_layer);
  sweep(program, source, out, layer, 0, terrain::horizon_directions);
}

std::array<Grid<float>, terrain::horizon_directions> read_horizons(const gl::Texture& texture, int layer) {
  std::array<Grid<float>, terrain::horizon_directions> result;
  const int w = texture.width(), h = texture.height();
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
  for (int half = 0; half < 2; ++half) {
    glGetTextureSubImage(texture.id(), 0, 0, 0, layer + half, w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                         static_cast<GLsizei>(bytes.size()), bytes.data());
    for (int c = 0; c < 4; ++c) {
      Grid<float>& grid = result[static_cast<std::size_t>(half * 4 + c)];
      grid = Grid<float>(w, h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          grid.at(x, y) =
              static_cast<float>(bytes[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                        static_cast<std::size_t>(x)) *
                                           4 +
                                       static_cast<std::size_t>(c)]) /
              255.0f;
    }
  }
  return result;
}

void HorizonMap::update(const gl::Texture& heightmap, int generation, const noise::WorldWindow& window,
                        const glm::vec3& sun_direction, float height_scale) {
  const bool current = &heightmap == source_ && generation == generation_ && window == window_;
  if (!current) {
    if (&heightmap != job_source_ || generation != job_generation_ || !(window == job_window_)) {
      job_source_ = &heightmap;  // a new map: its sweep starts (again) from the first direction
      job_generation_ = generation;
      job_window_ = window;
      job_next_ = 0;
    }
    make_horizons(heightmap, generation, window);
  }
  if (sun_direction != lit_sun_ || height_scale != lit_height_scale_) {
    pass_.light(*texture_, *light_, 0, 1, sun_direction, height_scale);
    lit_sun_ = sun_direction;
    lit_height_scale_ = height_scale;
  }
}

// Sweeps the job's next directions into pending_ (all of them when nothing is drawn yet); when the
// last is done, pending_ becomes the drawn horizons and their light is made again.
void HorizonMap::make_horizons(const gl::Texture& heightmap, int generation,
                               const noise::WorldWindow& window) {
  // Above 2049 samples a side the horizons take every stride-th sample: a quarter of the memory and
  // time at 4097, and a shadow's edge still within two samples. They then cover (out_size - 1) * stride
  // samples of the window (covered_extent), the last few beyond it clamped.
  const int size = heightmap.width();
  const int stride = (size - 1 + 2047) / 2048;
  const int out_size = (size - 1) / stride + 1;
  gl::TextureDesc desc;
  desc.internal_format = GL_RGBA8;
  desc.width = desc.height = out_size;
  desc.layers = 2;
  if (!pending_ || pending_->width() != out_size) pending_ = std::make_unique<gl::Texture>(desc);
  HorizonPass::Source source;
  source.spacing = window.extent / static_cast<float>(size - 1);
  source.stride = stride;
  const bool first_map = !texture_;
  const int count = first_map ? terrain::horizon_directions - job_next_
                              : std::min(directions_per_update_, terrain::horizon_directions - job_next_);
  pass_.run(heightmap, source, *pending_, 0, job_next_, count);
  job_next_ += count;
  if (job_next_ < terrain::horizon_directions) return;
  std::swap(texture_, pending_);
  if (!light_ || light_->width() != out_size) {
    desc.internal_format = GL_RG8;
    desc.layers = 1;
    light_ = std::make_unique<gl::Texture>(desc);
  }
  source_ = &heightmap;
  generation_ = generation;
  window_ = window;
  covered_extent_ =
      window.extent * static_cast<float>((out_size - 1) * stride) / static_cast<float>(size - 1);
  lit_height_scale_ = -1.0f;  // the light of the new horizons
  job_source_ = nullptr;
  job_generation_ = -1;
}

void HorizonMap::bind() const {
  if (light_) light_->bind(RELIEF_UNIT_LIGHT);
}

bool HorizonMap::reload_shaders() {
  const bool changed = pass_.reload_shaders();
  if (changed) {
    generation_ = -1;
    job_source_ = nullptr;
  }
  return changed;
}

}  // namespace relief::render
