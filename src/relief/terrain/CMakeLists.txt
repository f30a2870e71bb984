add_library(relief_terrain
  heightfield_ops.cpp)
add_library(relief::terrain ALIAS relief_terrain)
target_link_libraries(relief_terrain PUBLIC relief::core PRIVATE relief_warnings)
