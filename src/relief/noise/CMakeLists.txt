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
# The tests force each compiled target in turn; builds that only need the code to exist (the fuzzers,
# whose sanitised compile of the kernels takes minutes per target) compile the baseline alone.
if(RELIEF_SIMD_ALL_TARGETS)
  set_source_files_properties(terrain_batch.cpp PROPERTIES COMPILE_DEFINITIONS HWY_COMPILE_ALL_ATTAINABLE)
else()
  set_source_files_properties(terrain_batch.cpp PROPERTIES COMPILE_DEFINITIONS HWY_COMPILE_ONLY_STATIC)
endif()
# No fuzzer reaches the SIMD kernels, and clang's sanitised, coverage-instrumented optimiser took about
# ten minutes on them (3 s unoptimised): the fuzz build compiles them for linking only.
if(RELIEF_BUILD_FUZZERS)
  set_source_files_properties(terrain_batch.cpp PROPERTIES COMPILE_OPTIONS -O0)
endif()
