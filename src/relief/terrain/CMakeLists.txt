add_library(relief_terrain
  heightfield_ops.cpp
  boulder.cpp
  drainage_network.cpp
  hydraulic.cpp
  stage.cpp
  stage_worker.cpp
  stream_power.cpp
  thermal.cpp
  drainage.cpp
  fft.cpp
  terrain_statistics.cpp
  horizon.cpp)
add_library(relief::terrain ALIAS relief_terrain)
target_link_libraries(relief_terrain PUBLIC relief::core relief::noise PRIVATE relief_warnings)
# The GPU pass repeats the reference's float operations one for one (no fused multiply-adds there either).
set_source_files_properties(hydraulic.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
