#include "relief/render/world.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <utility>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/gl/objects.hpp"
#include "relief/render/endless_terrain.hpp"
#include "relief/render/forest.hpp"
#include "relief/render/offscreen_target.hpp"
#include "relief/render/planet_camera.hpp"
#include "relief/render/planet_terrain.hpp"
#include "relief/render/terrain_scene.hpp"
#include "relief/vegetation/placement.hpp"

namespace relief::render {

WorldView view_looking_from(const glm::dvec3& eye, const glm::dvec3& target, float fov_deg) {
  WorldView view;
  view.eye = eye;
  view.camera = camera_looking_from(eye, target, fov_deg);
  return view;
}

WorldView planet_view(const PlanetCamera& camera, float fov_deg) {
  WorldView view = view_looking_from(camera.eye(), camera.eye() + camera.forward() * 1000.0, fov_deg);
  view.view_up = glm::vec3(camera.view_up());
  return view;
}

void World::plant(Forest&, const ForestRules&, bool, bool) {}

namespace {

// The sea's surface where it is above the ground, as every world's drawn surface has it.
double drawn_surface(double ground, const ShadingSettings& shading) {
  const auto scale = static_cast<double>(shading.height_scale);
  return shading.water ? std::max(ground * scale, static_cast<double>(shading.sea_level) * scale)
                       : ground * scale;
}

// The stats of a tiled world (EndlessTerrain, PlanetTerrain: the same accessors over their surface).
template <typename Tiled>
WorldStats tiled_stats(const char* name, const Tiled& tiled, std::size_t capacity, std::size_t triangles) {
  WorldStats stats;
  stats.name = name;
  stats.triangles = triangles;
  stats.tiled = true;
  stats.drawn_tiles = tiled.drawn_tiles();
  stats.pending_tiles = tiled.pending_tiles();
  stats.resident_tiles = tiled.resident_tiles();
  stats.tile_capacity = capacity;
  stats.memory_bytes = tiled.memory_bytes();
  return stats;
}

class WindowWorld final : public World {
 public:
  WindowWorld(const gl::ShaderLibrary& library, const WorldDesc& desc)
      : scene_(library, desc.preset, desc.stage_progress, desc.live, desc.cpu_generation) {}

  WorldKind kind() const override { return WorldKind::window; }
  void set_preset(const TerrainPreset& preset) override { scene_.set_preset(preset); }
  const TerrainPreset& preset() const override { return scene_.preset(); }
  bool update(const WorldView&, bool) override { return scene_.update(); }
  bool grows_trees() const override { return true; }

  void plant(Forest& forest, const ForestRules& rules, bool replant, bool) override {
    if (!replant && planted_generation_ == scene_.generation_count() && planted_forest_ == &forest) return;
    place_forest(forest, rules, scene_.drawn_heights(), scene_.preset().window);
    planted_generation_ = scene_.generation_count();
    planted_forest_ = &forest;
  }

  void draw(const WorldView& view) override {
    Camera camera = view.camera;
    camera.position = glm::vec3(view.eye);
    TerrainRenderer::View terrain_view{view.wireframe, view.show_levels, true, true, view.count_triangles};
    draw_scene(scene_, camera, view.aspect, terrain_view, view.forest);
    // Grid draws know their triangles; a tessellated draw counts them only when asked (a waiting query).
    if (scene_.preset().lod.mode != LodMode::tess)
      triangles_ = scene_.renderer().triangle_count();
    else if (view.count_triangles)
      triangles_ = scene_.renderer().last_triangle_count();
  }

  bool reload_shaders() override { return scene_.reload_shaders(); }
  std::string shader_error() const override { return scene_.shader_error(); }
  WorldStats stats() const override {
    WorldStats stats;
    stats.name = "window";
    stats.triangles = triangles_;
    return stats;
  }
  std::optional<double> ground_below(const glm::dvec3& point) const override {
    const std::optional<float> height = scene_.surface_height(point.x, point.z);
    if (!height) return std::nullopt;
    return static_cast<double>(*height);
  }
  WorldView default_view(const TerrainPreset& preset, const std::optional<glm::dvec3>& eye) const override {
    if (eye) {
      const noise::WorldWindow& w = preset.window;
      const double half = 0.5 * static_cast<double>(w.extent);
      return view_looking_from(*eye, glm::dvec3(w.origin_x + half, 0.0, w.origin_z + half),
                               preset.camera.fov_deg);
    }
    WorldView view;
    view.camera = orbit_camera(preset.camera, preset.window);
    view.eye = glm::dvec3(view.camera.position);
    return view;
  }
  TerrainScene* window_scene() override { return &scene_; }

 private:
  TerrainScene scene_;
  int planted_generation_ = -1;
  const Forest* planted_forest_ = nullptr;  // the forest planted last: a new one is planted again
  std::size_t triangles_ = 0;
};

class EndlessWorld final : public World {
 public:
  EndlessWorld(const gl::ShaderLibrary& library, const WorldDesc& desc)
      : preset_(desc.preset), terrain_(library, settings_of(desc)) {}

  WorldKind kind() const override { return WorldKind::endless; }
  void set_preset(const TerrainPreset& preset) override {
    if (!(preset.terrain == preset_.terrain)) noise::validate(preset.terrain);
    preset_ = preset;
  }
  const TerrainPreset& preset() const override { return preset_; }
  bool update(const WorldView& view, bool fill) override {
    terrain_.update(preset_.terrain, view.eye.x, view.eye.z, fill);
    return terrain_.generated_last_update() > 0;
  }
  bool grows_trees() const override { return true; }
  void plant(Forest& forest, const ForestRules& rules, bool replant, bool fill) override {
    if (replant || planted_forest_ != &forest) forest_ = EndlessForest();
    forest_.update(terrain_, forest, rules, fill ? terrain_.drawn_tiles() : 4);
    planted_forest_ = &forest;
  }
  void draw(const WorldView& view) override {
    EndlessTerrain::Frame frame = frame_of(view);
    TreeShadows shadows;
    if (view.forest) {
      Camera camera = view.camera;
      camera.position = glm::vec3(0.0f);
      shadows = view.forest->render_shadows(view.eye, preset_.shading,
                                            camera.projection(view.aspect) * camera.view());
    }
    frame.view.tree_shadows = &shadows;
    terrain_.draw(frame);
    if (view.count_triangles) triangles_ = terrain_.last_triangle_count();
    if (view.forest) draw_forest(*view.forest, frame);
  }
  bool reload_shaders() override { return terrain_.reload_shaders(); }
  std::string shader_error() const override { return terrain_.shader_error(); }
  WorldStats stats() const override {
    return tiled_stats("endless terrain", terrain_, terrain_.settings().capacity, triangles_);
  }
  // The tiles are the noise sampled, so the camera stands on the noise itself, exact between samples.
  std::optional<double> ground_below(const glm::dvec3& point) const override {
    if (!ground_ || !(ground_terrain_ == preset_.terrain)) {
      ground_.emplace(preset_.terrain);
      ground_terrain_ = preset_.terrain;
    }
    return drawn_surface(static_cast<double>(ground_->at(point.x, point.z)), preset_.shading);
  }
  WorldView default_view(const TerrainPreset& preset, const std::optional<glm::dvec3>& eye) const override {
    const glm::dvec3 from = eye.value_or(glm::dvec3(0.0, 600.0, 0.0));
    return view_looking_from(from, from + glm::dvec3(0.0, -0.35, -1.0), preset.camera.fov_deg);
  }

 private:
  static EndlessSettings settings_of(const WorldDesc& desc) {
    EndlessSettings settings;
    settings.target_edge_px = desc.preset.lod.target_edge_px;
    settings.cpu_generation = desc.cpu_generation;
    return settings;
  }
  EndlessTerrain::Frame frame_of(const WorldView& view) const {
    EndlessTerrain::Frame frame;
    frame.eye = view.eye;
    frame.camera = view.camera;
    frame.aspect = view.aspect;
    frame.shading = preset_.shading;
    frame.fog_distance = preset_.window.extent;
    frame.view.wireframe = view.wireframe;
    frame.view.show_levels = view.show_levels;
    frame.view.count_triangles = view.count_triangles;
    return frame;
  }

  TerrainPreset preset_;
  EndlessTerrain terrain_;
  EndlessForest forest_;
  const Forest* planted_forest_ = nullptr;
  mutable std::optional<noise::TerrainEvaluator> ground_;
  mutable noise::LayeredTerrain ground_terrain_;
  std::size_t triangles_ = 0;
};

class PlanetWorld final : public World {
 public:
  PlanetWorld(const gl::ShaderLibrary& library, const WorldDesc& desc)
      : preset_(desc.preset), planet_(library, params_of(desc), PlanetTerrain::Settings{}) {
    preset_.terrain = planet_.planet().terrain;
  }

  WorldKind kind() const override { return WorldKind::planet; }
  void set_preset(const TerrainPreset& preset) override {
    if (!(preset.terrain == planet_.planet().terrain)) {
      noise::PlanetParams changed = planet_.planet();
      changed.terrain = preset.terrain;
      planet_.set_planet(changed);
    }
    preset_ = preset;
  }
  const TerrainPreset& preset() const override { return preset_; }
  bool update(const WorldView& view, bool fill) override {
    planet_.update(view.eye, fill);
    return planet_.generated_last_update() > 0;
  }
  void draw(const WorldView& view) override {
    PlanetTerrain::Frame frame;
    frame.eye = view.eye;
    frame.camera = view.camera;
    frame.view_up = view.view_up;
    frame.aspect = view.aspect;
    frame.shading = preset_.shading;
    frame.wireframe = view.wireframe;
    frame.count_triangles = view.count_triangles;
    planet_.draw(frame);
    if (view.count_triangles) triangles_ = planet_.last_triangle_count();
  }
  bool reload_shaders() override { return planet_.reload_shaders(); }
  std::string shader_error() const override { return planet_.shader_error(); }
  WorldStats stats() const override {
    return tiled_stats("planet", planet_, PlanetTerrain::Settings{}.capacity, triangles_);
  }
  std::optional<double> ground_below(const glm::dvec3& point) const override {
    const double distance = glm::length(point);
    if (!(distance > 0.0)) return std::nullopt;
    return planet_.surface_height(point / distance, preset_.shading);
  }
  WorldView default_view(const TerrainPreset& preset, const std::optional<glm::dvec3>& eye) const override {
    return view_looking_from(eye.value_or(glm::dvec3(0.0, 0.9, 2.4) * planet_.planet().radius),
                             glm::dvec3(0.0), preset.camera.fov_deg);
  }

 private:
  static noise::PlanetParams params_of(const WorldDesc& desc) {
    noise::PlanetParams params;
    params.radius = desc.planet_radius;
    params.terrain = desc.planet_terrain ? *desc.planet_terrain : desc.preset.terrain;
    noise::validate(params);
    return params;
  }

  TerrainPreset preset_;
  PlanetTerrain planet_;
  std::size_t triangles_ = 0;
};

}  // namespace

std::unique_ptr<World> make_world(const gl::ShaderLibrary& library, const WorldDesc& desc) {
  switch (desc.kind) {
    case WorldKind::window:
      return std::make_unique<WindowWorld>(library, desc);
    case WorldKind::endless:
      return std::make_unique<EndlessWorld>(library, desc);
    case WorldKind::planet:
      return std::make_unique<PlanetWorld>(library, desc);
  }
  throw Error("make_world: unknown world kind");
}

ImageRgba8 render_world_image(World& world, const WorldView& view, int width, int height, int samples) {
  OffscreenTarget target(width, height, samples);
  gl::FramebufferScope restore;
  target.bind();
  WorldView sized = view;
  sized.aspect = static_cast<float>(width) / static_cast<float>(height);
  world.draw(sized);
  return target.read_pixels();
}

}  // namespace relief::render
