add_library(relief_terrain
  heightfield_ops.cpp
  boulder.cpp
  drainage_network.cpp
  stage.cpp
  stream_power.cpp
  thermal.cpp
  drainage.cpp
  fft.cpp
  terrain_statistics.cpp)
add_library(relief::terrain ALIAS relief_terrain)
target_link_libraries(relief_terrain PUBLIC relief::core relief::noise PRIVATE relief_warnings)
