include(GoogleTest)

# relief_add_test(name LABEL unit|gl SOURCES ... LIBS ...)
function(relief_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main relief_test_warnings)
  target_compile_definitions(${name} PRIVATE RELIEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

relief_add_test(test_core LABEL unit SOURCES core/test_core.cpp LIBS relief::core)
relief_add_test(test_noise LABEL unit SOURCES noise/test_perlin.cpp noise/test_fbm.cpp LIBS relief::noise)
relief_add_test(test_gl_heightmap LABEL gl SOURCES gl/test_heightmap_gpu.cpp LIBS relief::render)
