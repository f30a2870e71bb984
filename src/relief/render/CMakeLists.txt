add_library(relief_render
  noise_program.cpp
  heightmap_generator.cpp
  gpu_sampler.cpp
  erosion_gpu.cpp
  hydraulic_gpu.cpp
  stream_power_gpu.cpp
  camera.cpp
  terrain_renderer.cpp
  tessellation_lod.cpp
  tile_quadtree.cpp
  tile_array.cpp
  tiled_surface.cpp
  frame_uniforms.cpp
  horizon_pass.cpp
  atmosphere.cpp
  endless_terrain.cpp
  planet_terrain.cpp
  planet_camera.cpp
  mesh_renderer.cpp
  forest.cpp
  offscreen_target.cpp
  terrain_scene.cpp
  world.cpp
  tree_shadows.cpp)
add_library(relief::render ALIAS relief_render)
target_link_libraries(relief_render PUBLIC relief::gl relief::io relief::noise relief::terrain relief::vegetation PRIVATE relief_warnings)
