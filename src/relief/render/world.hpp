#pragma once
// One interface for the three worlds Relief draws: the preset's window (TerrainScene), the endless
// terrain (EndlessTerrain) and the planet (PlanetTerrain). The app (viewer, `relief render`) builds one
// with make_world and then updates, draws, renders, reloads and reports through it alone; what only
// one world has (the window's generation pipeline) is reached through window_scene().

#include <cstddef>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>

#include "relief/core/image.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/noise/layered_terrain.hpp"
#include "relief/render/camera.hpp"
#include "relief/terrain/stage.hpp"

namespace relief::render {

class Forest;
class PlanetCamera;
struct ForestRules;
class TerrainScene;

enum class WorldKind { window, endless, planet };

// Where a frame looks from, in any world: the eye in double precision (metres; the flat worlds have y
// up, the planet its centre at the origin) and the camera's orientation and lens (its position is not
// read: the eye is). The window draws from the eye rounded to float, in its own coordinates.
struct WorldView {
  glm::dvec3 eye{0.0, 500.0, 0.0};
  Camera camera;
  // The view's up vector: the planet's local vertical near the ground (PlanetCamera::view_up). Without
  // it the flat worlds' +y, and the planet's local vertical from afar.
  std::optional<glm::vec3> view_up;
  float aspect = 16.0f / 9.0f;
  bool wireframe = false;
  bool show_levels = false;      // tessellated draws: tint by level
  bool count_triangles = false;  // a query that waits for the GPU: stats().triangles counts this frame
  Forest* forest = nullptr;      // trees and boulders drawn with the ground (flat worlds; see plant)
};

// The view from `eye` towards `target` with a vertical field of view of `fov_deg`.
WorldView view_looking_from(const glm::dvec3& eye, const glm::dvec3& target, float fov_deg);
// What a PlanetCamera sees (eye, direction and up), with a lens of `fov_deg`.
WorldView planet_view(const PlanetCamera& camera, float fov_deg);

struct WorldStats {
  const char* name = "";          // "window", "endless terrain", "planet"
  std::size_t triangles = 0;      // of the last draw that counted them (grid draws always count)
  bool tiled = false;             // the figures below are the tiled surface's
  std::size_t drawn_tiles = 0;    // in the last draw
  std::size_t pending_tiles = 0;  // wanted by the eye, not yet generated (a coarser ancestor drawn)
  std::size_t resident_tiles = 0;
  std::size_t tile_capacity = 0;
  std::size_t memory_bytes = 0;  // GPU memory of the tiles, their horizons and light
};

class World {
 public:
  virtual ~World() = default;
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  virtual WorldKind kind() const = 0;
  // Takes the preset's terrain and shading (the window also its window, stages and LOD). The window
  // regenerates only when a generation parameter changed; the tiled worlds start their tiles again
  // when the terrain changed. Throws relief::Error for a terrain the world cannot draw, keeping the last.
  virtual void set_preset(const TerrainPreset& preset) = 0;
  // The preset drawn (the last set_preset that was taken); the planet's holds its own terrain when it was
  // made with one.
  virtual const TerrainPreset& preset() const = 0;
  // The work a frame allows before it is drawn: tiles within the budget (every wanted tile with `fill`,
  // for a first frame or a jump), the window's live map and erosion. True when the drawn ground changed.
  virtual bool update(const WorldView& view, bool fill = false) = 0;
  // Places trees and boulders on the drawn ground by `rules` (again from the start with `replant`; the
  // endless terrain a few tiles a call); views with `forest` set then draw them. The planet has none.
  virtual bool grows_trees() const { return false; }
  // With `fill` the endless terrain places every drawn tile at once (a render).
  virtual void plant(Forest& forest, const ForestRules& rules, bool replant, bool fill = false);
  // Sky, ground (and forest) into the framebuffer bound, over its viewport, clearing it.
  virtual void draw(const WorldView& view) = 0;
  // Rebuilds the programs whose files changed on disk (viewer --shader-dir); true if one was rebuilt.
  virtual bool reload_shaders() = 0;
  // The error of the last reload that failed (the previous program stays in use), or empty.
  virtual std::string shader_error() const = 0;
  virtual WorldStats stats() const = 0;
  // The drawn surface's height above the world's datum under `point` (the flat worlds' y = 0 under its
  // x and z; the planet's sphere of its radius along its direction), in metres of the height scale, the
  // sea's where that is higher; nullopt while nothing is known there.
  virtual std::optional<double> ground_below(const glm::dvec3& point) const = 0;
  // The view a render starts from without a camera given: the window's preset orbit, a view over the
  // endless terrain from 600 m ahead and down, the planet from 2.6 radii towards its centre; from `eye`
  // when given, in that direction (the window: towards its centre).
  virtual WorldView default_view(const TerrainPreset& preset,
                                 const std::optional<glm::dvec3>& eye = std::nullopt) const = 0;
  // The window's generation pipeline (live maps, stages, masks, height-map export); null elsewhere.
  virtual TerrainScene* window_scene() { return nullptr; }
};

struct WorldDesc {
  WorldKind kind = WorldKind::window;
  TerrainPreset preset;
  // Window: maps made in the background and stages eroding on a worker while the last map is drawn (the
  // viewer); without, each regeneration finishes before the next draw.
  bool live = false;
  // The CPU's SIMD path makes the maps and tiles (the faster choice on a software GL); the planet's
  // tiles are made on the GPU always.
  bool cpu_generation = false;
  terrain::StageProgress stage_progress;  // window: how the preset's stages advance
  double planet_radius = 6371000.0;
  // Planet: its terrain, in place of the preset's (whose layers are made for a window of kilometres).
  std::optional<noise::LayeredTerrain> planet_terrain;
};

// Throws relief::Error for a planet radius or terrain out of range.
std::unique_ptr<World> make_world(const gl::ShaderLibrary& library, const WorldDesc& desc);

// One frame of `world` offscreen, rows top to bottom (the view's aspect is the image's).
ImageRgba8 render_world_image(World& world, const WorldView& view, int width, int height, int samples = 4);

}  // namespace relief::render
