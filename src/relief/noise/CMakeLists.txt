add_library(relief_noise
  permutation.cpp
  perlin.cpp
  basis.cpp
  fbm.cpp
  layered_terrain.cpp
  planet.cpp
  solid_texture.cpp
  terrain_batch.cpp
  heightmap.cpp)
add_library(relief::noise ALIAS relief_noise)
target_link_libraries(relief_noise PUBLIC relief::core PRIVATE relief_warnings hwy::hwy Threads::Threads)
