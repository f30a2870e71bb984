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
  # The viewer's parts that the tests reach without a window (controllers, history, presets, files).
  add_library(relief_viewer STATIC
    viewer/camera_controller.cpp
    viewer/planet_controller.cpp
    viewer/input.cpp
    viewer/edit_history.cpp
    viewer/preset_library.cpp
    viewer/folder_listing.cpp
    viewer/file_dialog.cpp
    viewer/panel_widgets.cpp)
  target_include_directories(relief_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(relief_viewer PUBLIC relief::render relief::io relief_imgui_backends glfw PRIVATE relief_warnings)
  target_sources(relief PRIVATE viewer/viewer.cpp)
  target_link_libraries(relief PRIVATE relief_viewer relief_imgui_backends glfw)
  target_compile_definitions(relief PRIVATE RELIEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_definitions(relief PRIVATE RELIEF_HAS_VIEWER=1)
endif()
# `relief bench` records the commit of the checkout it was built from (git describe, at run time).
set_source_files_properties(cmd_bench.cpp PROPERTIES COMPILE_DEFINITIONS RELIEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
