#include "relief/render/forest.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "relief/core/error.hpp"
#include "relief/render/tessellation_lod.hpp"
#include "relief/terrain/boulder.hpp"
#include "relief/terrain/horizon.hpp"
#include "relief/vegetation/turtle.hpp"

namespace relief::render {

MeshSurface bark_surface(const noise::SolidTextureParams& bark) {
  MeshSurface surface;
  surface.material = bark;
  return surface;
}

MeshSurface leaf_surface() {
  MeshSurface surface;
  surface.base_colour = glm::vec3(0.22f, 0.42f, 0.16f);
  surface.two_sided = true;
  return surface;
}

namespace {
// mesh.vert.glsl's MeshInstance::turn: the turn, the horizons packed four to a float's bits, and which
// of the terrain's light the instance takes (1: its shadow, 2: its occlusion).
glm::vec4 instance_turn(const vegetation::TreeInstance& instance, const ShadingSettings& shading) {
  auto packed = [&](std::size_t first) {
    std::uint32_t bits = 0;
    for (std::size_t b = 0; b < 4; ++b) bits |= std::uint32_t{instance.horizons[first + b]} << (8 * b);
    return std::bit_cast<float>(bits);
  };
  const std::uint32_t flags =
      instance.shaded ? (shading.shadows ? 1u : 0u) | (shading.ambient_occlusion ? 2u : 0u) : 0u;
  return {instance.turn, packed(0), packed(4), std::bit_cast<float>(flags)};
}

MeshSurface billboard_surface(const gl::Texture& picture) {
  MeshSurface surface;
  surface.two_sided = true;
  surface.picture = &picture;
  return surface;
}
}  // namespace

Forest::Forest(const gl::ShaderLibrary& library, const std::vector<vegetation::LSystem>& species,
               const MaterialSettings& materials)
    : renderer_(library), materials_(materials) {
  if (species.empty()) throw Error("a forest needs at least one species");
  boulder_[0] = std::make_unique<GpuMesh>(terrain::make_boulder(9, 1.0f, 3));
  boulder_[1] = std::make_unique<GpuMesh>(terrain::make_boulder(9, 1.0f, 1));
  for (const vegetation::LSystem& system : species) {
    Species s;
    s.name = system.name;
    const vegetation::Skeleton skeleton =
        vegetation::interpret(vegetation::derive(system, system.iterations, system.seed), system.turtle);
    s.lods = vegetation::build_tree_lods(skeleton, system.turtle);
    // Drawn in their hundreds, trees take fewer sides than an export: 6 near, 3 further out.
    vegetation::TreeMeshSettings near;
    near.sides = 6;
    s.lods.full = vegetation::build_tree_mesh(skeleton, near);
    vegetation::TreeMeshSettings far;
    far.sides = 3;
    far.min_radius = 6.0 * system.turtle.tip_radius;
    far.leaf_fraction = 0.3;
    s.lods.simplified = vegetation::build_tree_mesh(skeleton, far);
    const vegetation::TreeMesh* meshes[2] = {&s.lods.full, &s.lods.simplified};
    for (int level = 0; level < 2; ++level) {
      s.bark[level] = std::make_unique<GpuMesh>(meshes[level]->bark);
      s.leaves[level] = std::make_unique<GpuMesh>(meshes[level]->leaves);
    }
    s.card = std::make_unique<GpuMesh>(s.lods.billboard);
    ShadingSettings light;
    s.impostor = render_impostor(
        renderer_,
        {{&s.lods.full.bark, bark_surface(materials_.bark)}, {&s.lods.full.leaves, leaf_surface()}},
        s.lods.low, s.lods.high, 256, light);
    species_.push_back(std::move(s));
  }
}

void Forest::draw(const Frame& frame) {
  const std::array<glm::vec4, 6> planes = frustum_planes(frame.rotation_view_projection);
  std::vector<std::vector<MeshInstance>> levels[3];
  for (auto& level : levels) level.assign(species_.size(), {});
  for (const vegetation::TreeInstance& tree : trees_) {
    if (tree.species < 0 || static_cast<std::size_t>(tree.species) >= species_.size()) continue;
    const Species& s = species_[static_cast<std::size_t>(tree.species)];
    const glm::dvec3 base(tree.x, tree.y * static_cast<double>(frame.height_scale), tree.z);
    const glm::vec3 relative(base - frame.eye);
    const double distance = static_cast<double>(glm::length(relative) / tree.scale);
    if (distance > distances.billboard) continue;
    // Culled by its bounding sphere.
    const glm::vec3 middle = relative + 0.5f * tree.scale * (s.lods.low + s.lods.high);
    const float radius = 0.5f * tree.scale * glm::length(s.lods.high - s.lods.low);
    bool outside = false;
    for (const glm::vec4& plane : planes)
      outside = outside || glm::dot(glm::vec3(plane), middle) + plane.w < -radius;
    if (outside) continue;
    const int level = distance < distances.full ? 0 : distance < distances.simplified ? 1 : 2;
    levels[level][static_cast<std::size_t>(tree.species)].push_back(
        {glm::vec4(relative, tree.scale), instance_turn(tree, frame.shading)});
  }
  // Boulders: near ones finer; each a metre across times its scale.
  std::vector<MeshInstance> rocks[2];
  for (const vegetation::TreeInstance& rock : boulders_) {
    const glm::vec3 relative(glm::dvec3(rock.x, rock.y * static_cast<double>(frame.height_scale), rock.z) -
                             frame.eye);
    const double distance = static_cast<double>(glm::length(relative) / rock.scale);
    if (distance > distances.boulders) continue;
    bool outside = false;
    for (const glm::vec4& plane : planes)
      outside = outside || glm::dot(glm::vec3(plane), relative) + plane.w < -1.2f * rock.scale;
    if (outside) continue;
    rocks[distance < 60.0 ? 0 : 1].push_back(
        {glm::vec4(relative, rock.scale), instance_turn(rock, frame.shading)});
  }
  // Every instance of the frame in one upload; each draw takes its range (bark and leaves share one).
  std::vector<MeshInstance> all;
  auto append = [&](const std::vector<MeshInstance>& part) {
    const std::size_t first = all.size();
    all.insert(all.end(), part.begin(), part.end());
    return first;
  };
  std::size_t rock_first[2];
  std::vector<std::size_t> firsts[3];
  for (int level = 0; level < 2; ++level) rock_first[level] = append(rocks[level]);
  for (int level = 0; level < 3; ++level)
    for (std::size_t k = 0; k < species_.size(); ++k) firsts[level].push_back(append(levels[level][k]));
  renderer_.upload(all);
  MeshRenderer::Frame mesh_frame{frame.rotation_view_projection, frame.shading, frame.fog_distance,
                                 static_cast<float>(frame.eye.y)};
  MeshSurface granite;
  granite.material = materials_.granite;
  drawn_boulders_ = rocks[0].size() + rocks[1].size();
  for (int level = 0; level < 2; ++level)
    renderer_.draw(*boulder_[level], granite, rock_first[level], rocks[level].size(), mesh_frame);
  last_triangles_ = 0;
  for (int level = 0; level < 3; ++level) {
    drawn_[level] = 0;
    for (std::size_t k = 0; k < species_.size(); ++k) {
      const std::size_t first = firsts[level][k], count = levels[level][k].size();
      if (count == 0) continue;
      drawn_[level] += count;
      const Species& s = species_[k];
      if (level < 2) {
        renderer_.draw(*s.bark[level], bark_surface(materials_.bark), first, count, mesh_frame);
        renderer_.draw(*s.leaves[level], leaf_surface(), first, count, mesh_frame);
        last_triangles_ += (s.bark[level]->triangles() + s.leaves[level]->triangles()) * count;
      } else {
        renderer_.draw(*s.card, billboard_surface(*s.impostor), first, count, mesh_frame);
        last_triangles_ += s.card->triangles() * count;
      }
    }
  }
}

TreeShadows Forest::render_shadows(const glm::dvec3& eye, const ShadingSettings& shading,
                                   const glm::mat4& rotation_view_projection) {
  const glm::vec3 sun = sun_direction(shading);
  if (!shading.shadows || sun.y <= 0.02f) return {};
  // A shadow reaches an instance's height over tan(sun elevation) from it: the view's frustum widened
  // by that (for instances up to 40 m) keeps every instance whose shadow can be seen.
  const std::array<glm::vec4, 6> planes = frustum_planes(rotation_view_projection);
  const float reach_of_shadow = 40.0f * std::sqrt(1.0f - sun.y * sun.y) / sun.y + 40.0f;
  auto may_be_seen = [&](const glm::vec3& relative) {
    for (const glm::vec4& plane : planes)
      if (glm::dot(glm::vec3(plane), relative) + plane.w < -reach_of_shadow) return false;
    return true;
  };
  Frame frame;
  frame.eye = eye;
  frame.shading = shading;
  frame.height_scale = shading.height_scale;
  // The instances near the eye, relative to it: the trees the frame draws as meshes. Those it draws in
  // full cast the shadow of their simplified mesh, the rest that of their billboard's crossed cards
  // (cut out by the picture's alpha), which from the sun is the tree's outline at a thousandth of the
  // triangles.
  const auto scale = static_cast<double>(frame.height_scale);
  auto near_eye = [&](const vegetation::TreeInstance& instance, glm::vec3& relative) {
    relative = glm::vec3(glm::dvec3(instance.x, instance.y * scale, instance.z) - frame.eye);
    return static_cast<double>(glm::length(glm::vec2(relative.x, relative.z))) <= shadow_radius &&
           may_be_seen(relative);
  };
  std::vector<std::vector<MeshInstance>> levels[2];
  for (auto& level : levels) level.assign(species_.size(), {});
  std::vector<MeshInstance> rocks;
  glm::vec3 sum(0.0f), relative;
  std::size_t count = 0;
  for (const vegetation::TreeInstance& tree : trees_) {
    if (tree.species < 0 || static_cast<std::size_t>(tree.species) >= species_.size()) continue;
    if (!near_eye(tree, relative)) continue;
    const double distance = static_cast<double>(glm::length(relative) / tree.scale);
    if (distance >= distances.simplified) continue;
    levels[distance < distances.full ? 0 : 1][static_cast<std::size_t>(tree.species)].push_back(
        {glm::vec4(relative, tree.scale), glm::vec4(tree.turn, 0.0f, 0.0f, 0.0f)});
    sum += relative;
    ++count;
  }
  for (const vegetation::TreeInstance& rock : boulders_) {
    if (!near_eye(rock, relative)) continue;
    rocks.push_back({glm::vec4(relative, rock.scale), glm::vec4(rock.turn, 0.0f, 0.0f, 0.0f)});
    sum += relative;
    ++count;
  }
  if (count == 0) return {};
  // An orthographic view along the sun, centred on the instances' mean, reaching past the highest tree
  // and the lowest ground near the eye.
  const glm::vec3 centre = sum / static_cast<float>(count);
  const auto radius = static_cast<float>(shadow_radius);
  const float reach = radius + 2000.0f;
  const glm::vec3 up = std::abs(sun.y) > 0.99f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::mat4 light_view = glm::lookAt(centre + sun * reach, centre, up);
  const glm::mat4 light_projection = glm::ortho(-radius, radius, -radius, radius, 1.0f, 2.0f * reach);
  const glm::mat4 light = light_projection * light_view;

  if (!shadow_map_) shadow_map_ = std::make_unique<TreeShadowMap>();
  std::vector<MeshInstance> all;
  auto append = [&](const std::vector<MeshInstance>& part) {
    const std::size_t first = all.size();
    all.insert(all.end(), part.begin(), part.end());
    return first;
  };
  const std::size_t rock_first = append(rocks);
  std::vector<std::size_t> firsts[2];
  for (int level = 0; level < 2; ++level)
    for (std::size_t k = 0; k < species_.size(); ++k) firsts[level].push_back(append(levels[level][k]));
  gl::FramebufferScope restore;
  shadow_map_->begin();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  renderer_.upload(all);
  MeshRenderer::Frame mesh_frame{light, frame.shading, frame.fog_distance, static_cast<float>(frame.eye.y)};
  mesh_frame.shading.atmosphere = false;  // depth alone: no air to prepare
  MeshSurface granite;
  granite.material = materials_.granite;
  renderer_.draw(*boulder_[1], granite, rock_first, rocks.size(), mesh_frame);
  for (int level = 0; level < 2; ++level)
    for (std::size_t k = 0; k < species_.size(); ++k) {
      const std::size_t first = firsts[level][k], n = levels[level][k].size();
      if (n == 0) continue;
      const Species& s = species_[k];
      if (level == 0) {
        renderer_.draw(*s.bark[1], bark_surface(materials_.bark), first, n, mesh_frame);
        renderer_.draw(*s.leaves[1], leaf_surface(), first, n, mesh_frame);
      } else {
        renderer_.draw(*s.card, billboard_surface(*s.impostor), first, n, mesh_frame);
      }
    }
  // [-1, 1] clip space onto the map's [0, 1]; a small bias keeps the ground under a tree's base lit.
  const glm::mat4 to_map = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.5f, 0.5f - 2e-4f)) *
                           glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
  return {&shadow_map_->depth(), to_map * light};
}

vegetation::PlacementSettings default_boulder_rules(const ShadingSettings& shading, double density) {
  vegetation::PlacementSettings settings;
  settings.sea_level = static_cast<double>(shading.sea_level);
  settings.water = shading.water;
  settings.spacing = 5.0;
  settings.seed = 77;
  settings.min_scale = 0.6;
  settings.max_scale = 2.2;
  settings.moisture.amplitude = 0.0f;
  settings.species.push_back({"Boulder", -1e9, 1e9, 50.0, density, 1.0});
  return settings;
}

void draw_forest(Forest& forest, const EndlessTerrain::Frame& frame) {
  Camera camera = frame.camera;
  camera.position = glm::vec3(0.0f);
  Forest::Frame f;
  f.eye = frame.eye;
  f.rotation_view_projection = camera.projection(frame.aspect) * camera.view();
  f.shading = frame.shading;
  f.fog_distance = frame.fog_distance;
  f.height_scale = frame.shading.height_scale;
  forest.draw(f);
}

ForestRules forest_rules(const Forest& forest, const TerrainPreset& preset, float density_factor) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < forest.species_count(); ++k) names.push_back(forest.species(k).name);
  ForestRules rules{
      default_forest_rules(preset.shading, names),
      default_boulder_rules(preset.shading, static_cast<double>(preset.trees.boulders * density_factor))};
  rules.trees.spacing = static_cast<double>(preset.trees.spacing);
  rules.trees.seed = preset.trees.seed;
  for (vegetation::SpeciesRule& rule : rules.trees.species)
    rule.density *= static_cast<double>(preset.trees.density * density_factor);
  rules.boulders.seed = preset.trees.seed ^ 0x5bd1e995u;
  return rules;
}

void place_forest(Forest& forest, const ForestRules& rules, const HeightField& heights,
                  const noise::WorldWindow& window) {
  const vegetation::Ground ground(heights, window);
  std::vector<vegetation::TreeInstance> trees =
      vegetation::place_trees(ground, rules.trees, window.origin_x, window.origin_z, window.extent);
  std::vector<vegetation::TreeInstance> boulders =
      vegetation::place_trees(ground, rules.boulders, window.origin_x, window.origin_z, window.extent);
  add_terrain_horizons(trees, heights, window);
  add_terrain_horizons(boulders, heights, window);
  forest.set_trees(std::move(trees));
  forest.set_boulders(std::move(boulders));
}

void add_terrain_horizons(std::vector<vegetation::TreeInstance>& instances, const HeightField& heights,
                          const noise::WorldWindow& window) {
  if (instances.empty() || heights.width() < 2 || heights.height() < 2) return;
  const int stride = heights.width() > 2049 || heights.height() > 2049 ? 2 : 1;
  const double spacing = static_cast<double>(window.extent) / (heights.width() - 1);
  const auto horizons = terrain::compute_horizons(heights, static_cast<float>(spacing), stride);
  const int columns = horizons[0].width(), rows = horizons[0].height();
  for (vegetation::TreeInstance& instance : instances) {
    // The nearest horizon sample to the base.
    const double step = spacing * stride;
    const int i =
        std::clamp(static_cast<int>(std::lround((instance.x - window.origin_x) / step)), 0, columns - 1);
    const int j =
        std::clamp(static_cast<int>(std::lround((instance.z - window.origin_z) / step)), 0, rows - 1);
    for (int k = 0; k < terrain::horizon_directions; ++k)
      instance.horizons[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(
          std::lround(std::clamp(horizons[static_cast<std::size_t>(k)].at(i, j), 0.0f, 1.0f) * 255.0f));
    instance.shaded = true;
  }
}

void EndlessForest::update(const EndlessTerrain& terrain, Forest& forest, const ForestRules& rules,
                           std::size_t budget) {
  std::unordered_map<TileKey, Placed, TileKeyHash> kept;
  std::size_t placed = 0;
  for (const TileKey& key : terrain.drawn()) {
    if (key.level > max_level_) continue;
    auto found = cache_.find(key);
    if (found != cache_.end()) {
      kept.emplace(key, std::move(found->second));
      continue;
    }
    if (placed >= budget) continue;
    const HeightField heights = terrain.read_tile(key);
    const vegetation::Ground ground(heights, terrain.tile_window(key));
    // The tile proper, without its apron: neighbours place their own.
    const double size = terrain.settings().layout.tile_size(key.level);
    const double x0 = static_cast<double>(key.x) * size, z0 = static_cast<double>(key.z) * size;
    Placed placed_here{vegetation::place_trees(ground, rules.trees, x0, z0, size),
                       vegetation::place_trees(ground, rules.boulders, x0, z0, size)};
    add_terrain_horizons(placed_here.trees, heights, terrain.tile_window(key));
    add_terrain_horizons(placed_here.boulders, heights, terrain.tile_window(key));
    kept.emplace(key, std::move(placed_here));
    ++placed;
  }
  // The forest's lists change only when a tile came or went: most frames keep them as they are.
  const bool changed = placed > 0 || kept.size() != cache_.size();
  cache_ = std::move(kept);
  if (!changed) return;
  std::vector<vegetation::TreeInstance> trees, boulders;
  for (const auto& [key, p] : cache_) {
    trees.insert(trees.end(), p.trees.begin(), p.trees.end());
    boulders.insert(boulders.end(), p.boulders.begin(), p.boulders.end());
  }
  forest.set_trees(std::move(trees));
  forest.set_boulders(std::move(boulders));
}

vegetation::PlacementSettings default_forest_rules(const ShadingSettings& shading,
                                                   const std::vector<std::string>& names) {
  const double beach = static_cast<double>(shading.sea_level + shading.beach_height);
  const double rock = static_cast<double>(shading.sea_level + shading.rock_height);
  vegetation::PlacementSettings settings;
  settings.sea_level = static_cast<double>(shading.sea_level);
  settings.water = shading.water;
  settings.spacing = 3.0;
  settings.moisture.frequency = 1.0f / 600.0f;
  settings.moisture.amplitude = 0.9f;
  settings.moisture.octaves = 4.0f;
  settings.moisture.seed = 31;
  // One rule per species, in the forest's order: a tree's species index is an index into both.
  const std::vector<vegetation::SpeciesRule> known = {
      {"Oak", beach + 2.0, beach + 0.55 * (rock - beach), 28.0, 30.0, 1.0},
      {"Hazel", beach + 1.0, beach + 0.6 * (rock - beach), 32.0, 15.0, 1.0},
      {"Scots pine", beach + 0.35 * (rock - beach), beach + 0.9 * (rock - beach), 30.0, 20.0, 1.0},
      {"Balsam fir", beach + 0.5 * (rock - beach), rock, 35.0, 45.0, 1.0},
      {"Dead tree", beach + 2.0, rock, 35.0, 1.5, 1.0}};
  bool any = false;
  for (const std::string& name : names) {
    const auto found =
        std::find_if(known.begin(), known.end(), [&](const auto& r) { return r.species == name; });
    // A species without a default rule grows nowhere until the viewer's Trees section gives it one.
    settings.species.push_back(found != known.end() ? *found
                                                    : vegetation::SpeciesRule{name, 0.0, 0.0, 0.0, 0.0, 1.0});
    any = any || found != known.end();
  }
  if (!any) throw Error("none of the forest's species has a default rule");
  return settings;
}

}  // namespace relief::render
