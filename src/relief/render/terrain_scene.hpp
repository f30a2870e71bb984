#pragma once

#include "relief/core/image.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/erosion_gpu.hpp"
#include "relief/render/heightmap_generator.hpp"
#include "relief/render/terrain_renderer.hpp"

namespace relief::render {

// A preset turned into pictures: the GPU height map, generated once and again only when a generation
// parameter changes, run through the preset's stages (erosion; GPU passes where a stage has one), and
// the renderer that draws it. The viewer, `relief render` and `relief bench` all draw through this one
// class.
class TerrainScene {
 public:
  // `stage_progress` hears how the preset's stages advance, here and in every later regeneration.
  TerrainScene(const gl::ShaderLibrary& library, const TerrainPreset& preset,
               terrain::StageProgress stage_progress = {});

  // Takes new settings; regenerates the height map only if layers, stages, window or size differ.
  void set_preset(const TerrainPreset& preset);
  const TerrainPreset& preset() const { return preset_; }

  void draw(const Camera& camera, float aspect, const TerrainRenderer::View& view = {});
  bool reload_shaders();
  // The error of the last shader reload that failed (the previous program stays in use), or empty.
  std::string shader_error() const;

  HeightmapGenerator& generator() { return generator_; }
  // The masks the stages made of the current height map (empty without stages).
  const std::map<std::string, HeightField, std::less<>>& masks() const { return masks_; }
  TerrainRenderer& renderer() { return renderer_; }
  int generation_count() const { return generation_count_; }
  double last_generation_ms() const { return last_generation_ms_; }

 private:
  void regenerate();

  TerrainPreset preset_;
  HeightmapGenerator generator_;
  StageRunnerGpu stage_runner_;
  terrain::StageProgress stage_progress_;
  std::map<std::string, HeightField, std::less<>> masks_;
  TerrainRenderer renderer_;
  gl::GpuTimer generation_timer_;
  int generation_count_ = 0;
  double last_generation_ms_ = -1.0;
};

class Forest;
// Draws a forest over what `scene` drew with the same camera (eye-relative, the terrain's height scale).
void draw_forest(Forest& forest, const TerrainScene& scene, const Camera& camera, float aspect);

// Renders one frame offscreen and returns it, rows top to bottom; with a forest, its trees too.
ImageRgba8 render_image(TerrainScene& scene, const Camera& camera, int width, int height, int samples = 4,
                        const TerrainRenderer::View& view = {}, Forest* forest = nullptr);

}  // namespace relief::render
