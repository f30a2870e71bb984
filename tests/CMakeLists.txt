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
relief_add_test(test_noise LABEL unit SOURCES noise/test_perlin.cpp noise/test_fbm.cpp noise/test_basis.cpp noise/test_fractal.cpp
                noise/test_derivative.cpp noise/test_periodic.cpp noise/test_layered_terrain.cpp noise/test_spectrum.cpp noise/test_planet.cpp noise/test_precision.cpp LIBS relief::noise)
relief_add_test(test_noise_simd LABEL unit SOURCES noise/test_terrain_batch.cpp LIBS relief::noise)
relief_add_test(test_gl_heightmap LABEL gl SOURCES gl/test_heightmap_gpu.cpp gl/test_erosion_gpu.cpp LIBS relief::render)
relief_add_test(test_gl_hydraulic LABEL gl SOURCES gl/test_hydraulic_gpu.cpp LIBS relief::render)
relief_add_test(test_gl_stream_power LABEL gl SOURCES gl/test_stream_power_gpu.cpp LIBS relief::render)
relief_add_test(test_io LABEL unit SOURCES io/test_png.cpp io/test_heightmap_file.cpp io/test_input_file.cpp io/test_readers_hostile.cpp LIBS relief::io)
relief_add_test(test_gl_shader LABEL gl SOURCES gl/test_shader.cpp LIBS relief::gl)
relief_add_test(test_render LABEL gl SOURCES render/test_render.cpp render/test_golden.cpp render/test_light.cpp render/test_atmosphere.cpp render/test_lod.cpp render/test_endless.cpp render/test_planet.cpp render/test_forest.cpp render/test_materials.cpp render/test_shader_variants.cpp render/test_world.cpp render/test_ground_materials.cpp LIBS relief::render)
if(RELIEF_BUILD_VIEWER)
  relief_add_test(test_viewer LABEL gl SOURCES viewer/test_viewer.cpp LIBS relief::io)
  target_compile_definitions(test_viewer PRIVATE RELIEF_BINARY="$<TARGET_FILE:relief>")
  add_dependencies(test_viewer relief)
  relief_add_test(test_viewer_logic LABEL unit SOURCES viewer/test_viewer_logic.cpp viewer/test_file_dialog.cpp
                  LIBS relief_viewer)
endif()
relief_add_test(test_preset LABEL unit SOURCES io/test_preset.cpp LIBS relief::io)
relief_add_test(test_erosion LABEL unit SOURCES terrain/test_stream_power.cpp terrain/test_thermal.cpp terrain/test_stage_worker.cpp LIBS relief::terrain)
relief_add_test(test_hydraulic LABEL unit SOURCES terrain/test_hydraulic.cpp LIBS relief::terrain relief::io)
relief_add_test(test_cli LABEL gl SOURCES
  cli/test_cli.cpp
  cli/test_cli_inputs.cpp
  cli/test_cli_outputs.cpp
  cli/test_cli_exports.cpp
  cli/test_cli_bench.cpp
  cli/test_cli_precision.cpp
  cli/test_cli_stages.cpp
  LIBS relief::io relief::render)
target_compile_definitions(test_cli PRIVATE RELIEF_BINARY="$<TARGET_FILE:relief>")
add_dependencies(test_cli relief)
relief_add_test(test_terrain LABEL unit SOURCES
  terrain/test_drainage.cpp
  terrain/test_fft.cpp
  terrain/test_terrain_statistics.cpp
  terrain/test_horizon.cpp
  LIBS relief::terrain relief::io)
relief_add_test(test_cli_analyze LABEL unit SOURCES
  cli/test_cli_analyze.cpp
  LIBS relief::io)
target_compile_definitions(test_cli_analyze PRIVATE RELIEF_BINARY="$<TARGET_FILE:relief>")
add_dependencies(test_cli_analyze relief)
relief_add_test(test_vegetation LABEL unit SOURCES vegetation/test_lsystem.cpp vegetation/test_turtle.cpp vegetation/test_placement.cpp LIBS relief::vegetation)
relief_add_test(test_camera LABEL unit SOURCES render/test_camera.cpp render/test_tessellation_rule.cpp render/test_tile_quadtree.cpp render/test_planet_camera.cpp LIBS relief::render)

if(RELIEF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
