#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "relief/gl/objects.hpp"
#include "relief/gl/shader.hpp"
#include "relief/io/preset.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/endless_terrain.hpp"
#include "relief/render/mesh_renderer.hpp"
#include "relief/render/tile_quadtree.hpp"
#include "relief/render/tree_shadows.hpp"
#include "relief/vegetation/lsystem.hpp"
#include "relief/vegetation/placement.hpp"
#include "relief/vegetation/tree_mesh.hpp"

namespace relief::render {

// Trees of several species drawn instanced at three distances: the full mesh near the eye, a simplified
// one further out, a billboard (two crossed cards with a picture of the tree rendered once) beyond,
// nothing past the far distance or outside the view. Instance positions are kept in double and drawn
// relative to the eye.
class Forest {
 public:
  struct Species {
    std::string name;
    vegetation::TreeLods lods;
    std::unique_ptr<GpuMesh> bark[2], leaves[2], card;  // [0] full, [1] simplified
    std::unique_ptr<gl::Texture> impostor;              // RGBA, the tree seen from the side
  };
  struct Distances {
    double full = 30.0;  // metres, times the tree's scale
    double simplified = 90.0;
    double billboard = 2500.0;
    double boulders = 400.0;  // metres, times the boulder's scale
  };

  // Grows each grammar (its own iterations and seed) and makes its meshes and its billboard picture.
  // Trunks wear the materials' bark, boulders their granite.
  Forest(const gl::ShaderLibrary& library, const std::vector<vegetation::LSystem>& species,
         const MaterialSettings& materials = {});

  // A tree's species is an index into the species the forest was made with (in that order).
  void set_trees(std::vector<vegetation::TreeInstance> trees) { trees_ = std::move(trees); }
  // Boulders in granite, drawn out to distances.boulders (their species index is ignored).
  void set_boulders(std::vector<vegetation::TreeInstance> boulders) { boulders_ = std::move(boulders); }
  const std::vector<vegetation::TreeInstance>& boulders() const { return boulders_; }
  const std::vector<vegetation::TreeInstance>& trees() const { return trees_; }
  std::size_t species_count() const { return species_.size(); }
  const Species& species(std::size_t k) const { return species_[k]; }

  struct Frame {
    glm::dvec3 eye{0.0};
    glm::mat4 rotation_view_projection{1.0f};  // projection times the view's rotation only
    ShadingSettings shading;
    float fog_distance = 1e9f;
    float height_scale = 1.0f;  // the terrain's display exaggeration: bases move with it
  };
  void draw(const Frame& frame);
  // The shadows the trees and boulders within `shadow_radius` (horizontally) of `eye` cast under the
  // shading's sun (bases at its height scale) into the view of `rotation_view_projection` (eye-relative,
  // as Frame's): their depth map seen from the sun, for the ground (TreeShadows); none with the
  // shading's shadows off, the sun below the horizon or nothing near. Instances whose shadow cannot
  // reach the view are left out. The framebuffer and viewport are restored.
  TreeShadows render_shadows(const glm::dvec3& eye, const ShadingSettings& shading,
                             const glm::mat4& rotation_view_projection);
  double shadow_radius = 90.0;  // metres: the map's half width (1024 texels: 18 cm a texel)

  // What the last draw drew, per level (full, simplified, billboard), summed over species.
  std::size_t drawn(int level) const { return drawn_[level]; }
  std::size_t drawn_boulders() const { return drawn_boulders_; }
  std::size_t last_triangles() const { return last_triangles_; }
  Distances distances;

 private:
  MeshRenderer renderer_;
  MaterialSettings materials_;
  std::vector<Species> species_;
  std::vector<vegetation::TreeInstance> trees_;
  std::vector<vegetation::TreeInstance> boulders_;
  std::unique_ptr<GpuMesh> boulder_[2];  // near, far
  std::size_t drawn_[3] = {0, 0, 0};
  std::size_t drawn_boulders_ = 0;
  std::size_t last_triangles_ = 0;
  std::unique_ptr<TreeShadowMap> shadow_map_;  // made at the first shadowed frame
};

// Boulders: density per hectare on ground up to 50 degrees steep, above water (metres of the preset).
vegetation::PlacementSettings default_boulder_rules(const ShadingSettings& shading, double density = 6.0);

// Gives each instance the terrain's horizons at its base (TreeInstance::horizons), from the horizons of
// `heights` over `window` (the map the instances were placed on; above 2049 samples a side every other
// sample), so that trees and boulders take the terrain's shadows and occlusion as its ground does.
void add_terrain_horizons(std::vector<vegetation::TreeInstance>& instances, const HeightField& heights,
                          const noise::WorldWindow& window);

// Draws a forest over the endless terrain's frame (the same lens and eye).
void draw_forest(Forest& forest, const EndlessTerrain::Frame& frame);

struct ForestRules {
  vegetation::PlacementSettings trees, boulders;
};
ForestRules forest_rules(const Forest& forest, const TerrainPreset& preset, float density_factor = 1.0f);

// Places trees and boulders by `rules` over `window` on `heights` (the height map the terrain is drawn
// from), each with the terrain's horizons at its base, and hands them to the forest.
void place_forest(Forest& forest, const ForestRules& rules, const HeightField& heights,
                  const noise::WorldWindow& window);

// Trees on the endless terrain: placed per drawn tile up to `max_level` (level-2 tiles are 1 km; coarser
// ones lie beyond the billboard distance) from the tile's own samples, a few new tiles a call, cached
// while the tile is drawn. Placement depends only on world coordinates, so a place keeps its trees when
// its tile is replaced by a finer or coarser one (their heights differ by the coarser sampling).
// The forest's tree and boulder lists are set again only when a tile came or went.
class EndlessForest {
 public:
  explicit EndlessForest(int max_level = 2) : max_level_(max_level) {}
  void update(const EndlessTerrain& terrain, Forest& forest, const ForestRules& rules,
              std::size_t budget = 4);
  std::size_t placed_tiles() const { return cache_.size(); }

 private:
  struct Placed {
    std::vector<vegetation::TreeInstance> trees, boulders;
  };
  int max_level_;
  std::unordered_map<TileKey, Placed, TileKeyHash> cache_;
};

// How trees look: trunks and branches in a wood solid texture (rings around each tree's vertical axis),
// leaves plain green and two-sided.
MeshSurface bark_surface(const noise::SolidTextureParams& bark = MaterialSettings{}.bark);
MeshSurface leaf_surface();

// The species rules a terrain preset suggests, one per name in that order (the forest's species order):
// broadleaves and shrubs low, firs and pines higher, a few dead trees everywhere, none on rock, snow or
// steep ground (the preset's colour bands).
vegetation::PlacementSettings default_forest_rules(const ShadingSettings& shading,
                                                   const std::vector<std::string>& species_names);

}  // namespace relief::render
