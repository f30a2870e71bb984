add_library(relief_vegetation
  expression.cpp
  lsystem.cpp
  turtle.cpp
  tree_mesh.cpp
  placement.cpp)
add_library(relief::vegetation ALIAS relief_vegetation)
target_link_libraries(relief_vegetation PUBLIC relief::core relief::noise PRIVATE relief_warnings)
