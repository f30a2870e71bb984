add_executable(relief
  main.cpp
  generation_options.cpp
  terrain_pipeline.cpp
  cmd_render.cpp
  cmd_heightmap.cpp
  cmd_sample.cpp
  cmd_bench.cpp
  cmd_view.cpp
  cmd_lsystem.cpp
  cmd_stages.cpp
  cmd_analyze.cpp)
target_link_libraries(relief PRIVATE relief::render relief::io CLI11::CLI11 relief_warnings)
target_include_directories(relief PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(RELIEF_BUILD_VIEWER)
  # Dear ImGui's GLFW and OpenGL 3 back ends ship as sources with libimgui-dev; they are compiled here
  # (without our warning set: they are not our code).
  set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
  add_library(relief_imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  target_include_directories(relief_imgui_backends SYSTEM PUBLIC /usr/include/imgui /usr/include/imgui/backends)
  target_link_libraries(relief_imgui_backends PUBLIC PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
  # ImGui 1.86's GL loader indexes past a function-pointer array by design; UBSan stops on it. Not our
  # code, so the sanitizer is off for these two files only.
  target_compile_options(relief_imgui_backends PRIVATE -fno-sanitize=undefined)
  target_sources(relief PRIVATE viewer/viewer.cpp viewer/camera_controller.cpp viewer/planet_controller.cpp)
  target_link_libraries(relief PRIVATE relief_imgui_backends glfw)
  target_compile_definitions(relief PRIVATE RELIEF_HAS_VIEWER=1)
endif()
# `relief bench` records the commit of the checkout it was built from (git describe, at run time).
set_source_files_properties(cmd_bench.cpp PROPERTIES COMPILE_DEFINITIONS RELIEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
