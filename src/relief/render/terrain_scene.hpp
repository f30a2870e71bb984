#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "relief/core/image.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/render/terrain_renderer.hpp"
#include "relief/terrain/stage_worker.hpp"

namespace relief::render {

// A preset turned into pictures: the GPU height map, generated once and again only when a generation
// parameter changes, run through the preset's stages (erosion; GPU passes where a stage has one), and
// the renderer that draws it. The viewer, `relief render` and `relief bench` all draw through this one
// class.
class TerrainScene {
 public:
  // `stage_progress` hears how the preset's stages advance, here and in every later regeneration.
  // With `live_stages` (the viewer) a regeneration draws the layer stack at once and runs the stages on
  // their C++ references in a worker thread, the drawn map following the heights they reach (update());
  // without, the stages run to the end, on their GPU passes, before the scene is drawn again.
  // With `cpu_generation` the layer stack's map comes from the CPU's SIMD path
  // (noise::generate_heightmap_cpu, the same floats) and is uploaded, and the stages run on their C++
  // references: the faster choice where the GPU is a software renderer.
  TerrainScene(const gl::ShaderLibrary& library, const TerrainPreset& preset,
               terrain::StageProgress stage_progress = {}, bool live_stages = false,
               bool cpu_generation = false);
  ~TerrainScene();
  TerrainScene(const TerrainScene&) = delete;
  TerrainScene& operator=(const TerrainScene&) = delete;

  // Takes new settings; regenerates the height map only if layers, stages, window or size differ.
  // Live: the regeneration runs in the background (a thread on the CPU path, bands of rows across frames
  // on the GPU path, each given about `band_budget_ms`) while the previous map is drawn; update() takes
  // the new map when it is complete. A new preset during a regeneration restarts it.
  void set_preset(const TerrainPreset& preset);
  const TerrainPreset& preset() const { return preset_; }

  struct GenerationStatus {
    bool running = false;   // a live regeneration is under way
    double fraction = 0.0;  // of its rows
    int size = 0;           // of the map being made
  };
  GenerationStatus generation_status() const;
  // Live: stops the regeneration under way and goes back to the preset whose map is drawn.
  void cancel_generation();
  // The layer stack's (or the stages') heights that are drawn, on the CPU: ground height queries.
  const HeightField& drawn_heights() const { return drawn_heights_; }
  // The drawn surface's height at world (x, z), bilinear (vegetation::Ground), times the height scale, or
  // the sea where it is higher; beyond the window, its edge's. nullopt before there is a map.
  std::optional<float> surface_height(double x, double z) const;
  double band_budget_ms = 8.0;

  // Live stages: takes the worker's newest heights (and its masks once it has finished) into the drawn
  // map; call once a frame on the GL thread. True when the drawn map changed.
  bool update();
  // The worker of live stages (null without): status, pause, cancel.
  terrain::StageWorker* stage_worker() { return live_stages_ ? &worker_ : nullptr; }
  // Live stages: runs them again from the layer stack's map.
  void rerun_stages();

  void draw(const Camera& camera, float aspect, const TerrainRenderer::View& view = {});
  bool reload_shaders();
  // The error of the last shader reload that failed (the previous program stays in use), or empty.
  std::string shader_error() const;

  HeightmapGenerator& generator() { return generator_; }
  // The masks the stages made of the current height map (empty without stages).
  const std::map<std::string, HeightField, std::less<>>& masks() const { return masks_; }
  // Draws the mask named `name` over the ground as a colour ramp from its least to its largest value
  // (of log10 where they span more than three decades); empty, or a mask the stages did not make: none.
  void show_mask(std::string_view name);
  const std::string& shown_mask() const { return shown_mask_; }
  TerrainRenderer& renderer() { return renderer_; }
  int generation_count() const { return generation_count_; }
  // The last generation of the layer stack's map: GPU time of its passes, or the CPU's wall time.
  double last_generation_ms() const { return last_generation_ms_; }
  bool cpu_generation() const { return cpu_generation_; }

 private:
  void regenerate();
  void start_live_generation();
  bool advance_live_generation();  // true when it finished and the map changed
  void finish_generation(HeightField layer_map, double milliseconds);
  void start_stages();  // live: the worker on layer_heights_

  // A live regeneration on the CPU path: its own thread, cancelled and joined by its owner.
  struct CpuJob {
    std::atomic<bool> cancel{false};
    std::atomic<bool> finished{false};
    std::atomic<int> rows_done{0};
    HeightField heights;
    std::string error;
    double milliseconds = 0.0;
    std::thread thread;
    ~CpuJob();
  };
  std::unique_ptr<CpuJob> cpu_job_;
  // A live regeneration on the GPU path: the next band's first row, and rows a band; the bands are read
  // back into pending_heights_ as they are made.
  std::optional<int> gpu_next_row_;
  int gpu_band_rows_ = 32;
  double gpu_generation_ms_ = 0.0;
  // A finished CPU map crossing to the staging texture a band a frame: the next row to upload.
  std::optional<int> upload_next_row_;
  int upload_band_rows_ = 256;
  HeightField pending_heights_;   // the map being finished (both paths)
  bool reserve_pending_ = false;  // the staging texture of the new size is allocated first, in a frame alone
  TerrainPreset drawn_preset_;    // whose map is drawn: what cancel_generation() goes back to
  HeightField drawn_heights_;

  TerrainPreset preset_;
  HeightmapGenerator generator_;
  const gl::ShaderLibrary* library_;
  std::optional<StageRunnerGpu> stage_runner_;  // made at the first GPU run of stages: its programs cost
  terrain::StageProgress stage_progress_;
  std::map<std::string, HeightField, std::less<>> masks_;
  std::string shown_mask_;
  std::optional<gl::Texture> mask_texture_;  // of shown_mask_, made when first drawn
  TerrainRenderer::MaskOverlay mask_overlay_;
  bool mask_stale_ = true;
  void update_ground_masks();
  std::optional<gl::Texture> ground_masks_;  // the materials' masks (update_ground_masks), if any
  bool ground_masks_stale_ = true;
  int heights_version_ = 0;  // changes with every new height map, live erosion's included
  bool live_stages_ = false;
  bool cpu_generation_ = false;
  HeightField layer_heights_;  // live: the layer stack's map, where each run of the stages starts
  terrain::StageWorker worker_;
  TerrainRenderer renderer_;
  gl::GpuTimer generation_timer_;
  bool gpu_timing_pending_ = false;  // the timer's result of the last GPU generation is not read yet
  int generation_count_ = 0;
  double last_generation_ms_ = -1.0;
};

class Forest;
// Draws a forest over what `scene` drew with the same camera (eye-relative, the terrain's height scale).
void draw_forest(Forest& forest, const TerrainScene& scene, const Camera& camera, float aspect);

// Draws the scene into the framebuffer bound and, with a forest, its trees and their shadows on the
// ground (those need the shading's shadows on).
void draw_scene(TerrainScene& scene, const Camera& camera, float aspect, TerrainRenderer::View view,
                Forest* forest);

// Renders one frame offscreen and returns it, rows top to bottom; with a forest, its trees too.
ImageRgba8 render_image(TerrainScene& scene, const Camera& camera, int width, int height, int samples = 4,
                        const TerrainRenderer::View& view = {}, Forest* forest = nullptr);

}  // namespace relief::render
