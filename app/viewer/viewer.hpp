#pragma once

#include <string>

#include "generation_options.hpp"
#include "relief/io/preset.hpp"

namespace relief::app {

struct ViewerOptions {
  TerrainPreset preset;
  std::string preset_path;  // shown in the preset field; where Save writes by default
  std::string shader_dir;   // empty: embedded shaders
  int width = 1280;
  int height = 720;
  int samples = 4;
  int frames = 0;          // quit after this many frames; 0 runs until the window closes
  std::string screenshot;  // saved from the last frame when quitting after `frames`
  bool infinite = false;   // fly over the endless terrain instead of the preset's window
  bool planet = false;     // orbit the planet (radius below) instead
  double radius = 6371000.0;
  // The planet's layers, as every --planet command picks them (GenerationOptions::planet_terrain).
  noise::LayeredTerrain planet_terrain;
  bool trees = false;                   // start with the forest grown (the Trees section toggles it)
  std::string species_dir = "species";  // .lsys grammars of the forest
  PathOptions path;                     // where the window's height map is generated
};

int run_viewer(const ViewerOptions& options);

}  // namespace relief::app
