#include "relief/render/terrain_scene.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/noise/heightmap.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/vegetation/placement.hpp"

namespace relief::render {

namespace {
bool same_generation(const TerrainPreset& a, const TerrainPreset& b) {
  return a.terrain == b.terrain && a.stages == b.stages && a.window == b.window &&
         a.heightmap_size == b.heightmap_size;
}
}  // namespace

TerrainScene::TerrainScene(const gl::ShaderLibrary& library, const TerrainPreset& preset,
                           terrain::StageProgress stage_progress, bool live_stages, bool cpu_generation)
    : preset_(preset),
      generator_(library),
      library_(&library),
      stage_progress_(std::move(stage_progress)),
      live_stages_(live_stages),
      cpu_generation_(cpu_generation),
      renderer_(library, preset.grid_size) {
  validate(preset_);
  renderer_.set_live(live_stages);  // live: no frame sweeps a whole map's horizons
  regenerate();  // the first map is made at once, live or not: there is nothing to draw before it
}

TerrainScene::~TerrainScene() = default;

TerrainScene::CpuJob::~CpuJob() {
  cancel = true;
  if (thread.joinable()) thread.join();
}

void TerrainScene::set_preset(const TerrainPreset& preset) {
  if (preset == preset_) return;  // the viewer hands its settings over every frame
  validate(preset);
  const bool regenerate_needed = !same_generation(preset, preset_);
  preset_ = preset;
  renderer_.set_grid_size(preset_.grid_size);
  if (!regenerate_needed) {
    if (same_generation(preset_, drawn_preset_)) drawn_preset_ = preset_;
    return;
  }
  if (live_stages_ && generation_count_ > 0) {
    start_live_generation();
  } else {
    regenerate();
  }
}

TerrainScene::GenerationStatus TerrainScene::generation_status() const {
  GenerationStatus status;
  if (cpu_job_) {
    status.running = true;
    status.size = preset_.heightmap_size;
    status.fraction = 0.9 * static_cast<double>(cpu_job_->rows_done.load()) / preset_.heightmap_size;
  } else if (upload_next_row_) {
    status.running = true;
    status.size = preset_.heightmap_size;
    status.fraction = 0.9 + 0.1 * static_cast<double>(*upload_next_row_) / preset_.heightmap_size;
  } else if (gpu_next_row_) {
    status.running = true;
    status.size = preset_.heightmap_size;
    status.fraction = static_cast<double>(*gpu_next_row_) / preset_.heightmap_size;
  }
  return status;
}

void TerrainScene::cancel_generation() {
  if (!cpu_job_ && !gpu_next_row_ && !upload_next_row_) return;
  cpu_job_.reset();  // cancels and joins
  gpu_next_row_.reset();
  upload_next_row_.reset();
  // Back to what the drawn map was made of; the settings that need no map (shading, ...) stay.
  preset_.terrain = drawn_preset_.terrain;
  preset_.stages = drawn_preset_.stages;
  preset_.window = drawn_preset_.window;
  preset_.heightmap_size = drawn_preset_.heightmap_size;
}

void TerrainScene::start_live_generation() {
  cpu_job_.reset();
  gpu_next_row_.reset();
  upload_next_row_.reset();
  reserve_pending_ = true;
  worker_.stop();  // its heights belong to the map being replaced
  if (cpu_generation_) {
    auto job = std::make_unique<CpuJob>();
    CpuJob* raw = job.get();
    job->thread =
        std::thread([raw, terrain = preset_.terrain, window = preset_.window, size = preset_.heightmap_size] {
          const auto start = std::chrono::steady_clock::now();
          try {
            noise::CpuGeneration how;
            // One hardware thread is left to the frames drawn meanwhile (llvmpipe draws on the CPU too).
            how.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
            how.rows_done = &raw->rows_done;
            how.cancel = &raw->cancel;
            raw->heights = noise::generate_heightmap_cpu(terrain, window, size, how);
          } catch (const std::exception& error) {
            raw->error = error.what();
          }
          raw->milliseconds =
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
          raw->finished = true;
        });
    cpu_job_ = std::move(job);
  } else {
    gpu_next_row_ = 0;
    gpu_generation_ms_ = 0.0;
  }
}

bool TerrainScene::advance_live_generation() {
  // Each step below does about a band's budget of work a frame; glFinish makes the time the GPU's.
  auto timed = [](auto&& work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    glFinish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  auto rows_for = [&](double ms, int rows) {
    const double ms_per_row = std::max(ms / rows, 1e-4);
    return std::clamp(static_cast<int>(band_budget_ms / ms_per_row), 1, preset_.heightmap_size);
  };
  const int size = preset_.heightmap_size;
  if (reserve_pending_) {
    // A new size's memory is a frame's work of its own: a 4097² texture costs llvmpipe about a frame in
    // page faults. On the CPU path it overlaps the job.
    reserve_pending_ = false;
    generator_.reserve_staging(size);
    // A moved-from map may keep its sizes without its values: the count tells.
    if (!cpu_job_ &&
        pending_heights_.size() != static_cast<std::size_t>(size) * static_cast<std::size_t>(size))
      pending_heights_ = HeightField(size, size);
    return false;
  }
  if (cpu_job_) {
    if (!cpu_job_->finished) return false;
    cpu_job_->thread.join();
    std::unique_ptr<CpuJob> job = std::move(cpu_job_);
    if (!job->error.empty()) throw Error(job->error);
    pending_heights_ = std::move(job->heights);
    last_generation_ms_ = job->milliseconds;
    upload_next_row_ = 0;
    return false;  // the upload starts next frame: this one may have waited for the job's last rows
  }
  if (upload_next_row_) {
    const int rows = std::clamp(upload_band_rows_, 1, size - *upload_next_row_);
    const double ms =
        timed([&] { generator_.upload_staged_rows(pending_heights_, *upload_next_row_, rows); });
    upload_band_rows_ = rows_for(ms, rows);
    *upload_next_row_ += rows;
    if (*upload_next_row_ < size) return false;
    upload_next_row_.reset();
    generator_.publish_staged();
    finish_generation(std::move(pending_heights_), last_generation_ms_);
    return true;
  }
  if (!gpu_next_row_) return false;
  const int rows = std::clamp(gpu_band_rows_, 1, size - *gpu_next_row_);
  const double ms = timed([&] {
    generator_.generate_rows(preset_.terrain, preset_.window, size, *gpu_next_row_, rows);
    generator_.read_staged_rows(pending_heights_, *gpu_next_row_, rows);
  });
  gpu_generation_ms_ += ms;
  gpu_band_rows_ = rows_for(ms, rows);
  *gpu_next_row_ += rows;
  if (*gpu_next_row_ < size) return false;
  gpu_next_row_.reset();
  generator_.publish_staged();
  finish_generation(std::move(pending_heights_), gpu_generation_ms_);
  return true;
}

void TerrainScene::finish_generation(HeightField layer_map, double milliseconds) {
  last_generation_ms_ = milliseconds;
  masks_.clear();
  worker_.stop();
  layer_heights_ = preset_.stages.empty() ? HeightField() : layer_map;
  drawn_heights_ = std::move(layer_map);
  drawn_preset_ = preset_;
  start_stages();
  ++generation_count_;
  ++heights_version_;
  mask_stale_ = ground_masks_stale_ = true;
}

void TerrainScene::regenerate() {
  cpu_job_.reset();
  gpu_next_row_.reset();
  upload_next_row_.reset();
  HeightField cpu_heights;
  if (cpu_generation_) {
    const auto start = std::chrono::steady_clock::now();
    cpu_heights = noise::generate_heightmap_cpu(preset_.terrain, preset_.window, preset_.heightmap_size);
    last_generation_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    generator_.upload(cpu_heights);
  } else {
    generation_timer_.begin();
    generator_.generate(preset_.terrain, preset_.window, preset_.heightmap_size);
    generation_timer_.end();
    gpu_timing_pending_ = true;
  }
  auto layer_map = [&] { return cpu_generation_ ? std::move(cpu_heights) : generator_.read_back(); };
  masks_.clear();
  if (live_stages_) {
    worker_.stop();
    drawn_heights_ = layer_map();
    layer_heights_ = preset_.stages.empty() ? HeightField() : drawn_heights_;
    start_stages();  // the texture holds the layer stack's map already
  } else if (!preset_.stages.empty()) {
    const double spacing = static_cast<double>(preset_.window.extent) / (preset_.heightmap_size - 1);
    terrain::TerrainMaps maps{layer_map(), spacing, spacing, {}, world_sea_level(preset_)};
    if (cpu_generation_) {
      terrain::run_stages(maps, preset_.stages, stage_progress_);
    } else {
      if (!stage_runner_) stage_runner_.emplace(*library_);
      stage_runner_->run(maps, preset_.stages, stage_progress_);
    }
    generator_.upload(maps.height);
    drawn_heights_ = std::move(maps.height);
    masks_ = std::move(maps.masks);
  } else {
    drawn_heights_ = layer_map();
  }
  drawn_preset_ = preset_;
  ++generation_count_;
  ++heights_version_;
  mask_stale_ = ground_masks_stale_ = true;
}

std::optional<float> TerrainScene::surface_height(double x, double z) const {
  if (drawn_heights_.width() < 2 || drawn_heights_.height() < 2) return std::nullopt;
  const vegetation::Ground ground(drawn_heights_, drawn_preset_.window);
  const ShadingSettings& shading = preset_.shading;
  const float height = static_cast<float>(ground.height(x, z)) * shading.height_scale;
  return shading.water ? std::max(height, shading.sea_level * shading.height_scale) : height;
}

void TerrainScene::rerun_stages() {
  if (!live_stages_ || preset_.stages.empty() || layer_heights_.empty()) return;
  generator_.upload(layer_heights_);
  drawn_heights_ = layer_heights_;
  ++heights_version_;
  start_stages();
}

void TerrainScene::start_stages() {
  if (preset_.stages.empty() || layer_heights_.empty()) return;
  const double spacing = static_cast<double>(preset_.window.extent) / (preset_.heightmap_size - 1);
  masks_.clear();
  mask_stale_ = ground_masks_stale_ = true;
  worker_.start(terrain::TerrainMaps{layer_heights_, spacing, spacing, {}, world_sea_level(preset_)},
                preset_.stages);
}

bool TerrainScene::update() {
  if (!live_stages_) return false;
  const bool generated = advance_live_generation();
  std::optional<HeightField> heights = worker_.take_heights();
  // Heights of another size belong to a run that a regeneration at another size has replaced.
  const bool fits =
      heights && heights->width() == preset_.heightmap_size && heights->height() == preset_.heightmap_size;
  if (fits) {
    generator_.upload(*heights);
    drawn_heights_ = std::move(*heights);
    ++heights_version_;
  }
  if (auto masks = worker_.take_masks()) {
    masks_ = std::move(*masks);
    mask_stale_ = ground_masks_stale_ = true;
  }
  return fits || generated;
}

void TerrainScene::show_mask(std::string_view name) {
  if (name == shown_mask_) return;
  shown_mask_ = std::string(name);
  mask_stale_ = true;
}

bool TerrainScene::reload_shaders() {
  const bool generator_changed = generator_.reload_shaders();
  if (generator_changed) regenerate();
  const bool renderer_changed = renderer_.reload_shaders();
  return generator_changed || renderer_changed;
}

std::string TerrainScene::shader_error() const {
  std::string error = generator_.shader_error();
  return error.empty() ? renderer_.shader_error() : error;
}

// The masks the ground's materials read (ground.glsl), one RGBA8 texel per sample: sediment, wetness,
// scree (the thermal stage's talus) and water depth, each x / (x + k) for metres (k of 0.5, 0.3 and
// 1 m), so that thin layers keep their precision; none without any of them.
void TerrainScene::update_ground_masks() {
  constexpr std::array<std::pair<std::string_view, float>, 4> channels = {
      {{"sediment", 0.5f}, {"wetness", 0.0f}, {"talus", 0.3f}, {"water_depth", 1.0f}}};
  const HeightField* found[4] = {};
  int width = 0, height = 0;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const auto mask = masks_.find(channels[c].first);
    if (mask == masks_.end() || mask->second.width() < 1) continue;
    found[c] = &mask->second;
    width = mask->second.width();
    height = mask->second.height();
  }
  if (width == 0) {
    ground_masks_.reset();
    return;
  }
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!found[c] || found[c]->width() != width || found[c]->height() != height) continue;
    const float k = channels[c].second;
    const auto values = found[c]->values();
    for (std::size_t i = 0; i < values.size(); ++i) {
      const float v = std::isfinite(values[i]) ? std::max(values[i], 0.0f) : 0.0f;
      const float encoded = k > 0.0f ? v / (v + k) : std::min(v, 1.0f);
      texels[i * 4 + c] = static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
    }
  }
  gl::TextureDesc desc;
  desc.internal_format = GL_RGBA8;
  desc.width = width;
  desc.height = height;
  if (!ground_masks_ || ground_masks_->width() != width || ground_masks_->height() != height)
    ground_masks_.emplace(desc);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  ground_masks_->upload(GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
}

void TerrainScene::draw(const Camera& camera, float aspect, const TerrainRenderer::View& view) {
  if (gpu_timing_pending_) {
    const double generation = generation_timer_.last_ms();
    if (generation >= 0.0) {
      last_generation_ms_ = generation;
      gpu_timing_pending_ = false;
    }
  }
  TerrainRenderer::Frame frame;
  frame.heightmap = &generator_.texture();
  frame.heightmap_generation = heights_version_;
  if (mask_stale_) {
    mask_stale_ = false;
    mask_overlay_ = {};
    const auto mask = masks_.find(shown_mask_);
    if (mask != masks_.end()) {
      const HeightField& values = mask->second;
      float low = values.values().empty() ? 0.0f : values.values()[0], high = low,
            least_positive = std::numeric_limits<float>::max();
      for (float v : values.values()) {
        low = std::min(low, v);
        high = std::max(high, v);
        if (v > 0.0f) least_positive = std::min(least_positive, v);
      }
      gl::TextureDesc desc;
      desc.internal_format = GL_R32F;
      desc.width = values.width();
      desc.height = values.height();
      if (!mask_texture_ || mask_texture_->width() != desc.width || mask_texture_->height() != desc.height)
        mask_texture_.emplace(desc);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      mask_texture_->upload(GL_RED, GL_FLOAT, values.data());
      mask_overlay_.texture = &*mask_texture_;
      mask_overlay_.logarithmic = low >= 0.0f && high > 1000.0f * least_positive;
      mask_overlay_.low = mask_overlay_.logarithmic ? std::log10(least_positive) : low;
      mask_overlay_.high = mask_overlay_.logarithmic ? std::log10(high) : high;
    }
  }
  frame.mask = mask_overlay_;
  if (ground_masks_stale_) {
    ground_masks_stale_ = false;
    update_ground_masks();
  }
  frame.ground_masks = ground_masks_ ? &*ground_masks_ : nullptr;
  frame.lod = preset_.lod;
  frame.window = drawn_preset_.window;  // the drawn map's window: a new one shows once its map is made
  frame.shading = preset_.shading;
  frame.camera = camera;
  frame.aspect = aspect;
  frame.view = view;
  renderer_.draw(frame);
}

void draw_forest(Forest& forest, const TerrainScene& scene, const Camera& camera, float aspect) {
  // The terrain's projection with the view's rotation only: trees are drawn relative to the eye.
  Forest::Frame frame;
  frame.eye = glm::dvec3(camera.position);
  frame.rotation_view_projection =
      camera.projection(aspect) * glm::lookAt(glm::vec3(0.0f), camera.forward(), glm::vec3(0.0f, 1.0f, 0.0f));
  frame.shading = scene.preset().shading;
  frame.fog_distance = scene.preset().window.extent;
  frame.height_scale = scene.preset().shading.height_scale;
  forest.draw(frame);
}

ImageRgba8 render_image(TerrainScene& scene, const Camera& camera, int width, int height, int samples,
                        const TerrainRenderer::View& view, Forest* forest) {
  OffscreenTarget target(width, height, samples);
  gl::FramebufferScope restore;
  target.bind();
  draw_scene(scene, camera, static_cast<float>(width) / static_cast<float>(height), view, forest);
  return target.read_pixels();
}

void draw_scene(TerrainScene& scene, const Camera& camera, float aspect, TerrainRenderer::View view,
                Forest* forest) {
  TreeShadows shadows;
  if (forest) {
    const glm::mat4 rotation_view_projection =
        camera.projection(aspect) *
        glm::lookAt(glm::vec3(0.0f), camera.forward(), glm::vec3(0.0f, 1.0f, 0.0f));
    shadows =
        forest->render_shadows(glm::dvec3(camera.position), scene.preset().shading, rotation_view_projection);
  }
  view.tree_shadows = &shadows;
  scene.draw(camera, aspect, view);
  if (forest) draw_forest(*forest, scene, camera, aspect);
}

}  // namespace relief::render
