add_library(relief_io
  preset.cpp
  binary_file.cpp
  png.cpp
  tiff.cpp
  exr.cpp
  obj.cpp
  heightmap_file.cpp)
add_library(relief::io ALIAS relief_io)
target_link_libraries(relief_io PUBLIC relief::core relief::noise relief::terrain nlohmann_json::nlohmann_json PRIVATE PNG::PNG relief_warnings)
